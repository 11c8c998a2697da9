#pragma once
// The SRD solvent of the 3-D slot (geometry/Slot.h), one collision interval
// at a time:
//   1. stream every particle over dt with the body force g along +y,
//      bouncing back at the walls (Slot::stream), and bin it into the cell
//      sums of the grid shifted by a random (sx, sy, sz) in [0, 1)^3;
//   2. per cell, the centre-of-mass velocity u (with the virtual particles of
//      a wall-cut cell), a rotation by +alpha or -alpha about an axis uniform
//      on the sphere (Rotation3.h) and, every thermostat_interval steps, the
//      Maxwell-Boltzmann scaling thermostat: the real particles' relative
//      kinetic energy E about u is replaced by a draw kT G, G ~ Gamma of shape
//      (3/2)(n - 1) in a bulk cell and (3/2) n (1 - 1/(n + n_virtual)) in a
//      wall-cut one, so every velocity relative to u is scaled by sqrt(kT G / E);
//   3. rotate every velocity, v' = u + s R (v - u);
//   4. every sort_interval steps, re-order the particles by fixed cell.
// Virtual wall particles fill a wall-cut cell (x and z walls, and the corner
// cells cut by both) up to M with the rule of WallFiller.h (rest or mirror;
// the mirror's reference fluid is the same column and layer in the
// wall_mirror_rows rows on either side along y).
//
// Random numbers, a pure function of (seed, step, cell) as in 2-D: the grid
// shift from Rng(seed, GridShift, step, 0) (three uniforms); per cell, the
// Philox block (Collision, step, cell, 0): bit 0 of word 0 the sign (set:
// +alpha), words 1 and 2 the axis (Rng::unitOpen each); the thermostat's
// Gamma draw from Rng(seed, Collision, step, cell, 1); the virtual particles
// from Rng(seed, WallFill, step, cell).
//
// Determinism: particles are binned in kChunks fixed contiguous chunks, each
// into its own cell sums, added in chunk order; every other pass is per cell
// or per particle. The result is bitwise the same on any number of threads.
//
// 2-D runs do not come here: their solver (SrdCollision, sim/Integrator) is
// unchanged, and so are their numbers.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/PhaseClock.h"
#include "geometry/Slot.h"
#include "solvent/SlotCollision.h"
#include "solvent/SolventParams.h"

namespace clogsim {

/// The 3-D solvent as a structure of arrays (positions a0, velocities a0/t0).
struct SolventParticles3 {
  std::vector<double> x, y, z, vx, vy, vz;
  std::vector<std::uint32_t> cell;  ///< scratch: collision cell of this step
  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    for (auto* a : {&x, &y, &z, &vx, &vy, &vz}) a->resize(n);
    cell.resize(n);
  }
  static constexpr std::size_t bytesPerParticle() { return 6 * sizeof(double) + sizeof(std::uint32_t); }
};

/// Particle `id`'s initial position r and velocity v in `slot` (before the
/// box's net momentum is taken out): a pure function of (seed, id).
void initialParticle3(const Slot& slot, const SolventParams& params, std::uint64_t seed, std::uint32_t id,
                      double r[3], double v[3]);
/// round(M V): the particles of a new slot. Throws ConfigError for an impossible box.
std::size_t initialParticleCount3(const SlotBox& box, const SolventParams& params);

/// Rotates every particle of `p` by the rotation of its cell (p.cell) and
/// zeroes the `chunks` arrays of `cells` sums for the next step, in one
/// parallel pass: the last pass of a collision step.
void rotateAndZeroSums(SolventParticles3& p, const SlotRotation* rot, std::vector<SlotCellSums>* sums, int chunks,
                       std::size_t cells);

class Srd3dSolvent {
 public:
  static constexpr int kChunks = 2;
  /// Particle range [b, e) of chunk k of n particles.
  static void chunkRange(int k, std::size_t n, std::size_t& b, std::size_t& e) {
    b = n * static_cast<std::size_t>(k) / kChunks;
    e = n * static_cast<std::size_t>(k + 1) / kChunks;
  }

  /// A slot filled with round(M V) particles uniform in it, velocities as
  /// params.initialVelocities says at kT, total momentum zero. g is the body
  /// force along +y, a0/t0^2. Throws ConfigError for an impossible box.
  Srd3dSolvent(const SlotBox& box, const SolventParams& params, double g, std::uint64_t seed);

  /// Continues from a saved state: `p` (positions and velocities, in their
  /// saved order) after `step` steps. Throws ConfigError if the count differs.
  void restore(SolventParticles3 p, std::uint64_t step);

  /// Advances by one collision interval.
  void step() { advance(1); }
  /// Advances by `steps` collision intervals.
  void advance(std::int64_t steps);
  /// One collision interval in which the particles marked in `held` (one
  /// flag per particle) do not stream: the caller has already moved them over
  /// the interval (the solvent near colloids, colloids/SphereDynamics.h);
  /// they are binned and collide where they are.
  void stepHolding(const std::vector<std::uint8_t>& held);

  const Slot& slot() const { return slot_; }
  const SolventParams& params() const { return params_; }
  SolventParticles3& particles() { return p_; }
  const SolventParticles3& particles() const { return p_; }
  std::uint64_t stepsDone() const { return step_; }
  double bodyForce() const { return g_; }
  GridShift3 gridShift(std::uint64_t step) const;

  /// Bytes held per particle: its arrays, the cell sums and rotations, the sort's scratch.
  double bytesPerParticle() const;
  /// Bytes held per collision cell: the chunks' sums and the rotation.
  static constexpr std::size_t bytesPerCell() { return kChunks * sizeof(Sums) + sizeof(Rotation); }
  /// Wall time per phase since construction, in step order: (name, seconds).
  std::vector<std::pair<std::string, double>> phaseSeconds() const;

 private:
  using Sums = SlotCellSums;
  using Rotation = SlotRotation;
  void streamAndBin(const GridShift3& s, const std::uint8_t* held);
  void oneStep(const std::uint8_t* held);
  void computeRotations();
  void rotateAndZero();
  Rotation cellRotation(int ix, int iy, int iz) const;
  void sortByCell();

  Slot slot_;
  SolventParams params_;
  double g_;
  std::uint64_t seed_;
  SlotCellRule rule_;
  std::uint64_t step_ = 0;
  SolventParticles3 p_;
  std::vector<Sums> sums_[kChunks];
  std::vector<Rotation> rot_;
  std::vector<std::uint32_t> order_, start_;
  std::vector<double> scratch_;
  enum Phase : std::size_t { kStreamBin, kCells, kRotate, kSort, kPhases };
  PhaseClock clock_{kPhases};
};

}  // namespace clogsim
