#include "solvent/SrdCollision.h"

#include <cmath>

#include "core/Units.h"
#include "solvent/WallFiller.h"

namespace clogsim {

SrdCollision::SrdCollision(const Box& box, const SolventParams& params)
    : grid_(box), params_(params) {
  const double alpha = units::degToRad(params.alphaDeg);
  cosA_ = std::cos(alpha);
  sinA_ = std::sin(alpha);
  for (auto& s : sums_) s.assign(grid_.cellCount(), CellSums{0, 0, 0, 0});
}

void SrdCollision::clearSums() {
  const auto n = static_cast<std::ptrdiff_t>(grid_.cellCount());
  for (auto& s : sums_) {
    CellSums* d = s.data();
#pragma omp for schedule(static)
    for (std::ptrdiff_t c = 0; c < n; ++c) d[c] = CellSums{0, 0, 0, 0};
  }
}

void SrdCollision::computeRotations(std::uint64_t seed, std::uint64_t step) {
  const auto ncell = static_cast<std::ptrdiff_t>(grid_.cellCount());
  const double m = params_.mass, kT = params_.kT, M = params_.density;
  const bool thermostat = params_.thermostat == Thermostat::MaxwellBoltzmannScaling;
  const bool fill = params_.virtualWallParticles && grid_.walls();
#pragma omp for schedule(static)
  for (std::ptrdiff_t c = 0; c < ncell; ++c) {
    CellSums t = sums_[0][c];
    for (int k = 1; k < kChunks; ++k) {
      const CellSums& o = sums_[k][c];
      t.n += o.n;
      t.px += o.px;
      t.py += o.py;
      t.v2 += o.v2;
    }
    CellSums& out = sums_[0][c];
    if (t.n == 0.0) continue;  // no particle will read this cell
    Rng rng(seed, RngStream::Collision, step, static_cast<std::uint32_t>(c));
    const double sign = (rng.u32() & 1u) ? 1.0 : -1.0;

    // Centre-of-mass velocity, with the virtual particles of a wall-cut cell.
    double mass = t.n * m, Px = t.px * m, Py = t.py * m, nTotal = t.n;
    if (fill && grid_.isWallColumn(grid_.columnOfCell(static_cast<std::size_t>(c)))) {
      Rng wallRng(seed, RngStream::WallFill, step, static_cast<std::uint32_t>(c));
      const VirtualFill v = fillWallCell(t.n, M, m, kT, 0.0, wallRng);
      mass += v.count * m;
      Px += v.px;
      Py += v.py;
      nTotal += v.count;
    }
    const double ux = Px / mass, uy = Py / mass;

    double scale = 1.0;
    if (thermostat) {
      // Relative kinetic energy of the real particles about u.
      const double e = 0.5 * m * (t.v2 - 2.0 * (ux * t.px + uy * t.py) + t.n * (ux * ux + uy * uy));
      const double shape = t.n * (1.0 - 1.0 / nTotal);  // d/2 (n - n/nTotal), d = 2
      if (shape > 0.0 && e > 0.0) scale = std::sqrt(kT * rng.gamma(shape) / e);
    }
    out = CellSums{ux, uy, scale * cosA_, sign * scale * sinA_};
  }
}

}  // namespace clogsim
