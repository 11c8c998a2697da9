#pragma once
// The collision rule of one cell of the 3-D slot's shifted grid, shared by
// the one-process solver (Srd3d.h) and an MPI rank's slab of it
// (parallel/DistributedSlot.h), so that both form the same rotation from the
// same sums:
//   * the cell's sums of its real particles (count, velocity, v^2), and in a
//     wall-cut cell the virtual particles (WallFiller.h) that fill it up to
//     M, their mean velocity from the mirror reference (the same column and
//     layer in the wall_mirror_rows rows on either side along y);
//   * its centre-of-mass velocity u, the sign and axis of the rotation and,
//     on thermostat steps, the Maxwell-Boltzmann scaling factor, all from
//     random numbers keyed by (seed, step, global cell id).
// Compiled once: the rule, the streaming and the binning (binSlotBlock,
// streamSlotBlock) are out-of-line functions that the one-process solver and
// the MPI ranks both call. Had each inlined its own copy, the compiler would
// be free to fuse a * b + c differently in each (it did: other bits in the
// two places, seen 2026-12-24), and the ranks would not reproduce one process.
//
// Exact sums (solvent.exact_sums): every velocity and v^2 is rounded to a
// multiple of 2^-32 a0/t0 before it is added (exactValue). Sums of such
// doubles below 2^21 in size are exact, so a cell's sums do not depend on
// the order of its particles, the threads or the MPI ranks that add them.
#include <cmath>
#include <cstdint>

#include "core/Random.h"
#include "geometry/Slot.h"
#include "solvent/SolventParams.h"
#include "solvent/SrdCollision.h"

namespace clogsim {

/// A cell's count, velocity sums (a0/t0) and sum of v^2.
struct SlotCellSums {
  double n, px, py, pz, v2;
  SlotCellSums& operator+=(const SlotCellSums& o) {
    n += o.n, px += o.px, py += o.py, pz += o.pz, v2 += o.v2;
    return *this;
  }
};

/// v rounded to the nearest multiple of 2^-32 (the fixed point of the exact sums).
inline double exactValue(double v) {
  return static_cast<double>(SrdCollision::fastFixed(v)) * (1.0 / SrdCollision::kFixedUnit);
}

/// The particles a solver streams at a time (streamSlotBlock's largest n).
inline constexpr std::size_t kSlotBlock = 256;

/// Slot::streamBlock over n <= kSlotBlock particles, compiled once. A
/// particle with held[i] != 0 (held may be null) stays as it was: the MD has
/// already moved it over the interval (colloids/SphereDynamics.h).
void streamSlotBlock(const Slot& slot, double* x, double* y, double* z, double* vx, double* vy, double* vz,
                     std::size_t n, double dt, double g, std::uint8_t* scratch, const std::uint8_t* held);

/// Marks a cell index that binSlotBlock skips (a particle bound elsewhere).
inline constexpr std::uint32_t kSkipCell = 1u << 31;

/// Adds particles [0, n) to sums[cell[i]] (count, velocity, v^2), each
/// rounded when `exact`; a cell with kSkipCell set is skipped.
void binSlotBlock(bool exact, SlotCellSums* sums, const std::uint32_t* cell, const double* vx, const double* vy,
                  const double* vz, std::size_t n);

/// A cell's rotation: v' = u + a w + b (q x w) + q (q . w), w = v - u
/// (Rodrigues' formula with q = n sqrt(s (1 - cos alpha)), a = s cos alpha,
/// b = +-s sin alpha / |q|; s the thermostat's factor). One cache line.
struct alignas(64) SlotRotation {
  double ux, uy, uz, qx, qy, qz, a, b;
  void apply(double& vx, double& vy, double& vz) const {
    const double wx = vx - ux, wy = vy - uy, wz = vz - uz;
    const double qw = qx * wx + qy * wy + qz * wz;
    const double cx = qy * wz - qz * wy, cy = qz * wx - qx * wz, cz = qx * wy - qy * wx;
    vx = ux + a * wx + b * cx + qx * qw;
    vy = uy + a * wy + b * cy + qy * qw;
    vz = uz + a * wz + b * cz + qz * qw;
  }
};

/// The grid shift of `step` (zero without solvent.grid_shift).
GridShift3 slotGridShift(const SolventParams& params, std::uint64_t seed, std::uint64_t step);

/// The rotation of the cells of one step.
class SlotCellRule {
 public:
  SlotCellRule(const Slot& slot, const SolventParams& params, std::uint64_t seed);
  /// Sets the step (its thermostat and random numbers).
  void beginStep(std::uint64_t step);
  /// Whether cell column ix, layer iz needs the mirror reference sums.
  bool needsReference(int ix, int iz) const {
    return params_.virtualWallParticles && params_.wallFill == WallFill::Mirror && slot_.wallCut(ix, iz);
  }
  /// The rotation of the non-empty cell (ix, iy, iz): `t` its sums, `ref`
  /// the reference rows' summed (n, px, py, pz) when needsReference (else ignored).
  SlotRotation rotation(const SlotCellSums& t, const SlotCellSums& ref, int ix, int iy, int iz) const;

 private:
  Slot slot_;
  SolventParams params_;
  std::uint64_t seed_, step_ = 0;
  Rng::Engine::key_type key_;
  double cosA_, sinA_;
  bool thermostat_ = false;
};

}  // namespace clogsim
