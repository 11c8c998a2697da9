#include "colloids/ColloidInsertion.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "core/Errors.h"
#include "core/Random.h"
#include "core/StopSignal.h"

namespace clogsim {
namespace {

// The accepted discs binned on a grid of cells at least `range` wide, so that
// "is any disc closer than range?" looks at the 3 x 3 cells around a point
// instead of every disc: the same answer as a scan of all discs, in O(1).
class DiscGrid {
 public:
  DiscGrid(const Box& box, double range, std::size_t discs)
      : box_(box), nx_(cellsAlong(box.lx, range, box, discs)), ny_(cellsAlong(box.ly, range, box, discs)),
        cells_(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_)) {}

  void add(std::size_t disc, double x, double y) { cells_[cellOf(x, y)].push_back(static_cast<std::uint32_t>(disc)); }

  /// The smallest squared distance from (x, y) to a disc of `col` in the cells around it (1e300 if none).
  double nearest2(const Colloids& col, double x, double y) const {
    int ixs[3], iys[3];
    const int nxs = around(static_cast<int>(x / box_.lx * nx_), nx_, !box_.walls(), ixs);
    const int nys = around(static_cast<int>(y / box_.ly * ny_), ny_, true, iys);
    double best = 1e300;
    for (int a = 0; a < nxs; ++a)
      for (int b = 0; b < nys; ++b)
        for (const std::uint32_t i : cells_[static_cast<std::size_t>(iys[b]) * nx_ + ixs[a]]) {
          double dx = x - col.x[i];
          if (!box_.walls()) dx = Box::minimumImage(dx, box_.lx);
          const double dy = Box::minimumImage(y - col.y[i], box_.ly);
          best = std::min(best, dx * dx + dy * dy);
        }
    return best;
  }

 private:
  // As many cells as fit at `range` wide, but not many more than there are discs.
  static int cellsAlong(double length, double range, const Box& box, std::size_t discs) {
    const double size = std::max(range, std::sqrt(box.area() / static_cast<double>(discs + 1)));
    return std::max(1, static_cast<int>(std::min(length / size, 1e6)));
  }
  // The distinct cell indices i-1, i, i+1 (wrapped when periodic, else clipped).
  static int around(int i, int n, bool periodic, int* out) {
    i = std::clamp(i, 0, n - 1);
    int count = 0;
    for (int d = -1; d <= 1; ++d) {
      int j = i + d;
      if (periodic) j = (j + n) % n;
      else if (j < 0 || j >= n) continue;
      if (std::find(out, out + count, j) == out + count) out[count++] = j;
    }
    return count;
  }
  std::size_t cellOf(double x, double y) const {
    const int ix = std::clamp(static_cast<int>(x / box_.lx * nx_), 0, nx_ - 1);
    const int iy = std::clamp(static_cast<int>(y / box_.ly * ny_), 0, ny_ - 1);
    return static_cast<std::size_t>(iy) * nx_ + ix;
  }

  Box box_;
  int nx_, ny_;
  std::vector<std::vector<std::uint32_t>> cells_;
};

std::string countKey(const ColloidParams& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", p.areaFraction);
  return p.count > 0 ? "colloids.count = " + std::to_string(p.count) : "colloids.area_fraction = " + std::string(buf);
}

}  // namespace

Colloids insertColloids(const Box& box, const SolventParams& solvent, const ColloidParams& p, std::uint64_t seed) {
  Colloids col;
  const std::size_t n = discCount(p, box.area());
  const double R = 0.5 * p.diameter, M = discMass(p, solvent);
  const double xlo = box.walls() ? R + p.insertGap : 0.0;
  const double xw = box.walls() ? box.lx - 2.0 * xlo : box.lx;
  const double minD = p.diameter + p.insertGap;
  const std::uint64_t maxAttempts = 1000 * static_cast<std::uint64_t>(n) + 100000;
  Rng rng(seed, RngStream::Colloids, 0, 0);
  DiscGrid grid(box, minD, n);
  std::uint64_t attempts = 0;
  while (col.size() < n) {
    if (++attempts > maxAttempts)
      throw ConfigError(countKey(p) + ": could insert only " + std::to_string(col.size()) + " of " +
                        std::to_string(n) + " discs without overlap in " + std::to_string(maxAttempts) +
                        " attempts; lower the number of discs or colloids.insert_gap");
    if (attempts % 4096 == 0) StopSignal::checkStop("colloid insertion");
    const double x = xlo + rng.uniform() * xw, y = rng.uniform() * box.ly;
    if (grid.nearest2(col, x, y) < minD * minD) continue;
    grid.add(col.size(), x, y);
    col.add(x, y, M, R);
  }
  const double sd = std::sqrt(solvent.kT / M);
  double px = 0.0, py = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    Rng v(seed, RngStream::Colloids, 1, static_cast<std::uint32_t>(i));
    col.vx[i] = sd * v.normal();
    col.vy[i] = sd * v.normal();
    px += col.vx[i];
    py += col.vy[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    col.vx[i] -= px / static_cast<double>(n);
    col.vy[i] -= py / static_cast<double>(n);
  }
  return col;
}

struct SolventRelocation::Grid {
  DiscGrid discs;
};

SolventRelocation::SolventRelocation(const Box& box, std::uint64_t seed, const Colloids& colloids, double reach)
    : box_(box), seed_(seed), colloids_(colloids), reach_(reach), r2_(reach * reach),
      grid_(std::make_unique<Grid>(Grid{DiscGrid(box, reach, colloids.size())})) {
  for (std::size_t i = 0; i < colloids.size(); ++i) grid_->discs.add(i, colloids.x[i], colloids.y[i]);
}

SolventRelocation::~SolventRelocation() = default;

void SolventRelocation::place(std::uint32_t id, double& x, double& y) const {
  if (grid_->discs.nearest2(colloids_, x, y) >= r2_) return;
  Rng rng(seed_, RngStream::InitPosition, 1, id);
  const double lx = box_.lx, ly = box_.ly;
  int draws = 0;
  do {
    if (++draws > kMaxRelocationDraws)
      throw ConfigError("could not place solvent particle " + std::to_string(id) + " outside the reach " +
                        std::to_string(reach_) + " a0 of the colloid-solvent repulsion in " +
                        std::to_string(kMaxRelocationDraws) +
                        " draws: the discs leave too little room; lower colloids.sigma_cs or the number of discs");
    x = std::min(rng.uniform() * lx, std::nextafter(lx, 0.0));
    y = std::min(rng.uniform() * ly, std::nextafter(ly, 0.0));
  } while (grid_->discs.nearest2(colloids_, x, y) < r2_);
}

void relocateSolvent(const Box& box, std::uint64_t seed, const Colloids& colloids, double reach, SolventParticles& p) {
  const SolventRelocation relocation(box, seed, colloids, reach);
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (j % 65536 == 0) StopSignal::checkStop("solvent relocation out of the colloids");
    relocation.place(static_cast<std::uint32_t>(j), p.x[j], p.y[j]);
  }
}

}  // namespace clogsim
