#include "colloids/SphereReach.h"

#include <algorithm>
#include <cmath>

#include "colloids/ReachBound.h"

namespace clogsim {
namespace {

// The cells [lo, hi] an interval [c - R, c + R] covers along an axis of n
// cells; `wrapped` maps a cell index into [0, n) or returns -1 beyond a wall.
int wrapped(int i, int n, bool walls) {
  if (walls) return i < 0 || i >= n ? -1 : i;
  return ((i % n) + n) % n;
}
double gap(int i, double c) { return std::max({0.0, i - c, c - (i + 1)}); }

}  // namespace

template <class F>
void SphereReach::forCells(const Spheres& s, std::size_t i, double R, F&& f) const {
  const int lx = slot_.box().lx, ly = slot_.box().ly, lz = slot_.box().lz;
  const double cx = s.x[i], cy = s.y[i], cz = s.z[i];
  for (int iz = static_cast<int>(std::floor(cz - R)); iz <= static_cast<int>(std::floor(cz + R)); ++iz) {
    const int wz = wrapped(iz, lz, slot_.wallsZ());
    if (wz < 0) continue;
    const double gz = gap(iz, cz);
    for (int iy = static_cast<int>(std::floor(cy - R)); iy <= static_cast<int>(std::floor(cy + R)); ++iy) {
      const double gy = gap(iy, cy);
      if (gy * gy + gz * gz > R * R) continue;
      const int wy = wrapped(iy, ly, false);
      for (int ix = static_cast<int>(std::floor(cx - R)); ix <= static_cast<int>(std::floor(cx + R)); ++ix) {
        const int wx = wrapped(ix, lx, slot_.wallsX());
        const double gx = gap(ix, cx);
        if (wx < 0 || gx * gx + gy * gy + gz * gz > R * R) continue;
        f((static_cast<std::size_t>(wz) * ly + wy) * lx + wx, gx * gx + gy * gy + gz * gz);
      }
    }
  }
}

void SphereReach::build(const Spheres& s, double radius) {
  const std::size_t ncell = slot_.fixedCellCount(), n = s.size();
  std::fill(start_.begin(), start_.end(), 0u);
  // A ball wider than a periodic box meets a cell more than once: each sphere is listed once per cell.
  seen_.assign(ncell, 0u);
  reachbound::clear(nearest_, ncell);
  for (std::size_t i = 0; i < n; ++i)
    forCells(s, i, radius, [&](std::size_t k, double d2) {
      reachbound::include(nearest_[k], d2);  // every image
      if (seen_[k] == i + 1) return;
      seen_[k] = static_cast<std::uint32_t>(i + 1);
      ++start_[k + 1];
    });
  reachbound::finish(nearest_);
  for (std::size_t k = 0; k < ncell; ++k) start_[k + 1] += start_[k];
  entries_.resize(start_[ncell]);
  fill_.assign(start_.begin(), start_.end() - 1);
  seen_.assign(ncell, 0u);
  for (std::size_t i = 0; i < n; ++i)
    forCells(s, i, radius, [&](std::size_t k, double) {
      if (seen_[k] == i + 1) return;
      seen_[k] = static_cast<std::uint32_t>(i + 1);
      entries_[fill_[k]++] = static_cast<std::uint32_t>(i);
    });
}

}  // namespace clogsim
