#include "colloids/SphereInsertion.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "colloids/ColloidInsertion.h"
#include "core/Errors.h"
#include "core/Random.h"
#include "core/StopSignal.h"

namespace clogsim {
namespace {

// The accepted spheres binned in cubes at least `range` wide: "is a sphere
// closer than range?" visits the 27 cubes around a point (each once).
class SphereGrid {
 public:
  SphereGrid(const Slot& slot, double range) : slot_(slot) {
    const double L[3] = {slot.lx(), slot.ly(), slot.lz()};
    for (int a = 0; a < 3; ++a) n_[a] = std::max(1, static_cast<int>(L[a] / range));
    cells_.resize(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]);
  }
  void add(std::size_t i, double x, double y, double z) { cells_[cellOf(x, y, z)].push_back(static_cast<std::uint32_t>(i)); }
  double nearest2(const Spheres& s, double x, double y, double z) const {
    // The cell and its neighbours along each axis, each once (an axis of
    // fewer than 3 cells has fewer); no allocation: this runs for every
    // solvent particle at the start of a run.
    const double r[3] = {x, y, z}, L[3] = {slot_.lx(), slot_.ly(), slot_.lz()};
    int around[3][3], count[3] = {0, 0, 0};
    for (int a = 0; a < 3; ++a) {
      const int c = std::clamp(static_cast<int>(r[a] / L[a] * n_[a]), 0, n_[a] - 1);
      for (int d = -1; d <= 1; ++d) {
        const int j = ((c + d) % n_[a] + n_[a]) % n_[a];  // walled axes: a wrapped cube is merely farther
        bool seen = false;
        for (int k = 0; k < count[a]; ++k) seen = seen || around[a][k] == j;
        if (!seen) around[a][count[a]++] = j;
      }
    }
    double best = 1e300;
    for (int kk = 0; kk < count[2]; ++kk)
      for (int jj = 0; jj < count[1]; ++jj)
        for (int ii = 0; ii < count[0]; ++ii) {
          const std::size_t cell =
              (static_cast<std::size_t>(around[2][kk]) * n_[1] + around[1][jj]) * n_[0] + around[0][ii];
          for (const std::uint32_t q : cells_[cell]) best = std::min(best, slot_.distance2(x, y, z, s.x[q], s.y[q], s.z[q]));
        }
    return best;
  }

 private:
  std::size_t cellOf(double x, double y, double z) const {
    const double r[3] = {x, y, z}, L[3] = {slot_.lx(), slot_.ly(), slot_.lz()};
    int c[3];
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(static_cast<int>(r[a] / L[a] * n_[a]), 0, n_[a] - 1);
    return (static_cast<std::size_t>(c[2]) * n_[1] + c[1]) * n_[0] + c[0];
  }
  Slot slot_;
  int n_[3];
  std::vector<std::vector<std::uint32_t>> cells_;
};

}  // namespace

double sphereMass(const ColloidParams& p, const SolventParams& solvent) {
  if (p.mass > 0.0) return p.mass;
  return solvent.density * solvent.mass * std::numbers::pi * p.diameter * p.diameter * p.diameter / 6.0;
}

Spheres insertSpheres(const Slot& slot, const SolventParams& solvent, const ColloidParams& p, std::uint64_t seed) {
  Spheres s;
  const auto n = static_cast<std::size_t>(std::max(0, p.count));
  const double R = 0.5 * p.diameter, M = sphereMass(p, solvent), minD = p.diameter + p.insertGap;
  const double lo = R + p.insertGap;
  const double x0 = slot.wallsX() ? lo : 0.0, xw = slot.wallsX() ? slot.lx() - 2.0 * lo : slot.lx();
  const double z0 = slot.wallsZ() ? lo : 0.0, zw = slot.wallsZ() ? slot.lz() - 2.0 * lo : slot.lz();
  if (n > 0 && (xw <= 0.0 || zw <= 0.0))
    throw ConfigError("colloids.diameter = " + std::to_string(p.diameter) + " a0 with insert_gap " +
                      std::to_string(p.insertGap) + " does not fit between the walls of the slot");
  const std::uint64_t maxAttempts = 1000 * static_cast<std::uint64_t>(n) + 100000;
  Rng rng(seed, RngStream::Colloids, 0, 0);
  SphereGrid grid(slot, minD);
  for (std::uint64_t attempts = 1; s.size() < n; ++attempts) {
    if (attempts > maxAttempts)
      throw ConfigError("colloids.count = " + std::to_string(n) + ": could insert only " + std::to_string(s.size()) +
                        " spheres without overlap in " + std::to_string(maxAttempts) +
                        " attempts; lower colloids.count or colloids.insert_gap");
    if (attempts % 4096 == 0) StopSignal::checkStop("sphere insertion");
    const double x = x0 + rng.uniform() * xw, y = rng.uniform() * slot.ly(), z = z0 + rng.uniform() * zw;
    if (grid.nearest2(s, x, y, z) < minD * minD) continue;
    grid.add(s.size(), x, y, z);
    s.add(x, y, z, M, R);
  }
  const double sd = std::sqrt(solvent.kT / M);
  double m[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    Rng v(seed, RngStream::Colloids, 1, static_cast<std::uint32_t>(i));
    s.vx[i] = sd * v.normal();
    s.vy[i] = sd * v.normal();
    s.vz[i] = sd * v.normal();
    m[0] += s.vx[i], m[1] += s.vy[i], m[2] += s.vz[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    s.vx[i] -= m[0] / static_cast<double>(n);
    s.vy[i] -= m[1] / static_cast<double>(n);
    s.vz[i] -= m[2] / static_cast<double>(n);
  }
  return s;
}

struct SolventRelocation3::Grid : SphereGrid {
  using SphereGrid::SphereGrid;
};

SolventRelocation3::SolventRelocation3(const Slot& slot, std::uint64_t seed, const Spheres& s, double reach)
    : slot_(slot), seed_(seed), spheres_(s), reach2_(reach * reach), grid_(std::make_unique<Grid>(slot, reach)) {
  for (std::size_t i = 0; i < s.size(); ++i) grid_->add(i, s.x[i], s.y[i], s.z[i]);
}

SolventRelocation3::~SolventRelocation3() = default;

void SolventRelocation3::place(std::uint32_t id, double& x, double& y, double& z) const {
  if (grid_->nearest2(spheres_, x, y, z) >= reach2_) return;
  const double L[3] = {slot_.lx(), slot_.ly(), slot_.lz()};
  Rng rng(seed_, RngStream::InitPosition, 1, id);
  int draws = 0;
  do {
    if (++draws > kMaxRelocationDraws)
      throw ConfigError("could not place solvent particle " + std::to_string(id) + " outside the reach " +
                        std::to_string(std::sqrt(reach2_)) + " a0 of the sphere-solvent repulsion: the spheres leave "
                        "too little room; lower colloids.count or colloids.sigma_cs");
    double* r[3] = {&x, &y, &z};
    for (int a = 0; a < 3; ++a) *r[a] = std::min(rng.uniform() * L[a], std::nextafter(L[a], 0.0));
  } while (grid_->nearest2(spheres_, x, y, z) < reach2_);
}

void relocateSolvent3(const Slot& slot, std::uint64_t seed, const Spheres& s, double reach, SolventParticles3& p) {
  const SolventRelocation3 relocation(slot, seed, s, reach);
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (j % 65536 == 0) StopSignal::checkStop("solvent relocation out of the spheres");
    relocation.place(static_cast<std::uint32_t>(j), p.x[j], p.y[j], p.z[j]);
  }
}

}  // namespace clogsim
