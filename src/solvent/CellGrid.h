#pragma once
// The SRD collision grid: unit cells shifted each step by a random vector
// (sx, sy), each component uniform in [0, 1) (Ihle-Kroll), which restores
// Galilean invariance when the mean free path is below a cell.
//
// A particle at (x, y) belongs to column ix = floor(x + sx), row
// iy = floor(y + sy) mod Ly. With walls at x = 0 and x = Lx there are Lx + 1
// columns: column 0 covers the fluid strip [0, 1 - sx) and column Lx covers
// [Lx - sx, Lx); both are cut by a wall. With periodic x there are Lx columns
// and ix wraps as well.
#include <cmath>
#include <cstdint>

#include "core/Box.h"

namespace clogsim {

struct GridShift {
  double sx = 0.0, sy = 0.0;  ///< a0, each in [0, 1)
};

class CellGrid {
 public:
  explicit CellGrid(const Box& box)
      : lx_(box.lx), ly_(box.ly), walls_(box.walls()), ncx_(box.walls() ? box.lx + 1 : box.lx) {}

  int columns() const { return ncx_; }
  int rows() const { return ly_; }
  std::size_t cellCount() const { return static_cast<std::size_t>(ncx_) * ly_; }
  bool walls() const { return walls_; }

  /// Fluid fraction of column ix (1 except for the two wall-cut columns).
  double fluidFraction(int ix, const GridShift& s) const {
    if (!walls_) return 1.0;
    if (ix == 0) return 1.0 - s.sx;
    if (ix == lx_) return s.sx;
    return 1.0;
  }

  std::uint32_t cellOf(double x, double y, const GridShift& s) const {
    int ix = static_cast<int>(x + s.sx);  // x + sx >= 0: truncation is floor
    int iy = static_cast<int>(y + s.sy);
    if (iy >= ly_) iy -= ly_;
    if (!walls_ && ix >= lx_) ix -= lx_;
    return static_cast<std::uint32_t>(iy * ncx_ + ix);
  }
  int columnOfCell(std::size_t c) const { return static_cast<int>(c % ncx_); }

 private:
  int lx_, ly_;
  bool walls_;
  int ncx_;
};

}  // namespace clogsim
