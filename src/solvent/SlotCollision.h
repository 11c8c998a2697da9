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
// Exact sums (solvent.exact_sums): every velocity and v^2 is rounded to a
// multiple of 2^-32 a0/t0 before it is added (exactValue). Sums of such
// doubles below 2^21 in size are exact, so a cell's sums do not depend on
// the order of its particles, the threads or the MPI ranks that add them.
#include <cmath>
#include <cstdint>

#include "core/Random.h"
#include "geometry/Slot.h"
#include "solvent/SolventParams.h"
#include "solvent/Rotation3.h"
#include "solvent/SrdCollision.h"
#include "solvent/WallFiller.h"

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

/// Adds one particle's velocity to a cell's sums, rounded when `Exact`.
template <bool Exact>
inline void addToSums(SlotCellSums& a, double vx, double vy, double vz) {
  const double v2 = vx * vx + vy * vy + vz * vz;
  a.n += 1.0;
  if constexpr (Exact) {
    a.px += exactValue(vx);
    a.py += exactValue(vy);
    a.pz += exactValue(vz);
    a.v2 += exactValue(v2);
  } else {
    a.px += vx;
    a.py += vy;
    a.pz += vz;
    a.v2 += v2;
  }
}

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

// Inline: the one-process solver and the ranks inline it into their cell loops.
inline SlotRotation SlotCellRule::rotation(const SlotCellSums& t, const SlotCellSums& refSums, int ix, int iy,
                                    int iz) const {
  const auto c = static_cast<std::uint32_t>(slot_.cellIndex(ix, iy, iz));
  const double m = params_.mass, kT = params_.kT, M = params_.density;
  VirtualFill3 v;
  if (params_.virtualWallParticles && slot_.wallCut(ix, iz) && t.n > 0.0) {
    const bool mirror = params_.wallFill == WallFill::Mirror;
    WallReference3 ref;
    if (mirror && refSums.n > 0.0)
      ref = {refSums.px / refSums.n, refSums.py / refSums.n, refSums.pz / refSums.n, refSums.n};
    Rng wallRng(seed_, RngStream::WallFill, step_, c);
    v = fillWallCell3(t.n, M, m, kT, wallRng, mirror ? &ref : nullptr);
  }
  const double mass = t.n + v.count > 0.0 ? (t.n + v.count) * m : m;
  const double ux = (t.px * m + v.px) / mass, uy = (t.py * m + v.py) / mass, uz = (t.pz * m + v.pz) / mass;
  const auto words = Rng::block(Rng::counter(RngStream::Collision, step_, c, 0), key_);
  const double sign = (words.v[0] & 1u) ? 1.0 : -1.0;
  const Vec3 axis = uniformAxis(Rng::unitOpen(words.v[1]), Rng::unitOpen(words.v[2]));
  double scale = 1.0;
  if (thermostat_ && t.n > 1.0) {
    Rng rng(seed_, RngStream::Collision, step_, c, 1);
    const double e = 0.5 * m * (t.v2 - 2.0 * (ux * t.px + uy * t.py + uz * t.pz) + t.n * (ux * ux + uy * uy + uz * uz));
    const double shape = 1.5 * (v.count > 0.0 ? t.n * (1.0 - 1.0 / (t.n + v.count)) : t.n - 1.0);
    if (e > 0.0) scale = std::sqrt(kT * rng.gamma(shape) / e);
  }
  const double d = std::sqrt(scale * (1.0 - cosA_));
  return {ux, uy, uz, d * axis.x, d * axis.y, d * axis.z, scale * cosA_, d > 0.0 ? sign * scale * sinA_ / d : 0.0};
}

}  // namespace clogsim
