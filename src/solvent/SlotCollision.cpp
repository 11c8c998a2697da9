#include "solvent/SlotCollision.h"

#include <algorithm>

#include "core/Units.h"
#include "solvent/Rotation3.h"
#include "solvent/WallFiller.h"

namespace clogsim {

GridShift3 slotGridShift(const SolventParams& params, std::uint64_t seed, std::uint64_t step) {
  if (!params.gridShift) return {};
  Rng rng(seed, RngStream::GridShift, step, 0);
  const double sx = rng.uniform(), sy = rng.uniform();
  return {sx, sy, rng.uniform()};
}

SlotCellRule::SlotCellRule(const Slot& slot, const SolventParams& params, std::uint64_t seed)
    : slot_(slot), params_(params), seed_(seed), key_(Rng::key(seed)) {
  const double alpha = units::degToRad(params.alphaDeg);
  cosA_ = std::cos(alpha);
  sinA_ = std::sin(alpha);
}

void SlotCellRule::beginStep(std::uint64_t step) {
  step_ = step;
  thermostat_ = params_.thermostat == Thermostat::MaxwellBoltzmannScaling &&
                step % static_cast<std::uint64_t>(params_.thermostatInterval) == 0;
}

SlotRotation SlotCellRule::rotation(const SlotCellSums& t, const SlotCellSums& refSums, int ix, int iy,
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

void streamSlotBlock(const Slot& slot, double* x, double* y, double* z, double* vx, double* vy, double* vz,
                     std::size_t n, double dt, double g, std::uint8_t* scratch, const std::uint8_t* held) {
  // The held particles are saved, the block streamed (a loop without
  // branches), and the held ones put back.
  std::size_t kept = 0;
  std::uint32_t keptAt[kSlotBlock];
  double keptState[kSlotBlock][6];
  if (held)
    for (std::size_t i = 0; i < n; ++i)
      if (held[i]) {
        keptAt[kept] = static_cast<std::uint32_t>(i);
        const double v[6] = {x[i], y[i], z[i], vx[i], vy[i], vz[i]};
        std::copy(v, v + 6, keptState[kept++]);
      }
  slot.streamBlock(x, y, z, vx, vy, vz, n, dt, g, scratch);
  for (std::size_t q = 0; q < kept; ++q) {
    const std::uint32_t i = keptAt[q];
    const double* v = keptState[q];
    x[i] = v[0], y[i] = v[1], z[i] = v[2], vx[i] = v[3], vy[i] = v[4], vz[i] = v[5];
  }
}

template <bool Exact>
static void binAll(SlotCellSums* sums, const std::uint32_t* cell, const double* vx, const double* vy, const double* vz,
                   std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (cell[i] & kSkipCell) continue;
    SlotCellSums& a = sums[cell[i]];
    const double v2 = vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i];
    a.n += 1.0;
    a.px += Exact ? exactValue(vx[i]) : vx[i];
    a.py += Exact ? exactValue(vy[i]) : vy[i];
    a.pz += Exact ? exactValue(vz[i]) : vz[i];
    a.v2 += Exact ? exactValue(v2) : v2;
  }
}

void binSlotBlock(bool exact, SlotCellSums* sums, const std::uint32_t* cell, const double* vx, const double* vy,
                  const double* vz, std::size_t n) {
  if (exact)
    binAll<true>(sums, cell, vx, vy, vz, n);
  else
    binAll<false>(sums, cell, vx, vy, vz, n);
}

}  // namespace clogsim
