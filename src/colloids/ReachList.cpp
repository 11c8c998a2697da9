#include "colloids/ReachList.h"

#include <algorithm>
#include <cmath>

#include "colloids/ReachBound.h"

namespace clogsim {

void ReachList::build(const Colloids& c, double radius) {
  const int lx = cells_.fixedColumns(), ly = cells_.fixedRows();
  const bool walls = cells_.channel().walls();
  const std::size_t ncell = cells_.fixedCellCount(), n = c.size();
  const double R = radius;
  std::fill(start_.begin(), start_.end(), 0u);
  // Every cell within R of colloid i (distance from the centre to the cell's square).
  auto forCells = [&](std::size_t i, auto&& f) {
    const int x0 = static_cast<int>(std::floor(c.x[i] - R)), x1 = static_cast<int>(std::floor(c.x[i] + R));
    const int y0 = static_cast<int>(std::floor(c.y[i] - R)), y1 = static_cast<int>(std::floor(c.y[i] + R));
    for (int ix = x0; ix <= x1; ++ix) {
      int cx = ix;
      if (walls) {
        if (cx < 0 || cx >= lx) continue;
      } else {
        cx = ((cx % lx) + lx) % lx;
      }
      const double ddx = std::max({0.0, ix - c.x[i], c.x[i] - (ix + 1)});
      for (int iy = y0; iy <= y1; ++iy) {
        const double ddy = std::max({0.0, iy - c.y[i], c.y[i] - (iy + 1)});
        if (ddx * ddx + ddy * ddy > R * R) continue;
        const int cy = ((iy % ly) + ly) % ly;
        f(static_cast<std::size_t>(cy) * static_cast<std::size_t>(lx) + static_cast<std::size_t>(cx),
          ddx * ddx + ddy * ddy);
      }
    }
  };
  // Counting pass (and the distance bounds), then fill.
  reachbound::clear(nearest_, ncell);
  for (std::size_t i = 0; i < n; ++i)
    forCells(i, [&](std::size_t k, double d2) {
      ++start_[k + 1];
      reachbound::include(nearest_[k], d2);
    });
  reachbound::finish(nearest_);
  for (std::size_t k = 0; k < ncell; ++k) start_[k + 1] += start_[k];
  entries_.resize(start_[ncell]);
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    forCells(i, [&](std::size_t k, double) { entries_[fill_[k]++] = static_cast<std::uint32_t>(i); });
}

}  // namespace clogsim
