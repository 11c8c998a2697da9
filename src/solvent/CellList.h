#pragma once
// The one cell list of the solvent: which unit cell a position belongs to, on
// the randomly shifted collision grid and on the fixed grid, and the order of
// the particles sorted by cell. Used by the collision (shifted cells), by the
// sort that keeps each cell's particles together in memory, by the field
// averages, and by the colloid reach lists (fixed cells); the colloids' own
// pair search uses coarser cells of side >= the pair cut-off instead (a
// unit-cell list would visit 49 cells per disc for a 4.5 a0 reach).
//
// Shifted grid: unit cells shifted each step by (sx, sy), each component
// uniform in [0, 1) (Ihle-Kroll), which restores Galilean invariance when the
// mean free path is below a cell. A particle at (x, y) is in column
// ix = floor(x + sx) (with walls there are Lx + 1 columns, the first and the
// last cut by a wall: geometry/Channel.h) and row iy = floor(y + sy) mod Ly;
// its cell is iy * columns + ix.
//
// Fixed grid: cell (i, j) covers [i, i + 1) x [j, j + 1), index j * Lx + i; a
// position on the wall x = Lx (bounce-back can leave one there) belongs to
// the last column.
//
// Sorting: a stable counting sort by fixed cell, row by row, so that the
// particles of one cell sit together and the collision's cell sums stay in
// cache. The order it produces is unique, hence the same on any number of
// threads.
#include <cstdint>
#include <vector>

#include "geometry/Channel.h"
#include "solvent/SolventParticles.h"

namespace clogsim {

struct GridShift {
  double sx = 0.0, sy = 0.0;  ///< a0, each in [0, 1)
};

class CellList {
 public:
  explicit CellList(const Channel& channel)
      : channel_(channel), lx_(channel.box().lx), ly_(channel.box().ly), ncx_(channel.collisionColumns()) {}

  const Channel& channel() const { return channel_; }

  // ---- the shifted collision grid --------------------------------------------
  int columns() const { return ncx_; }
  int rows() const { return ly_; }
  std::size_t cellCount() const { return static_cast<std::size_t>(ncx_) * ly_; }
  std::uint32_t cellOf(double x, double y, const GridShift& s) const {
    const int ix = channel_.shiftedColumn(x, s.sx);
    int iy = static_cast<int>(y + s.sy);
    if (iy >= ly_) iy -= ly_;
    return static_cast<std::uint32_t>(iy * ncx_ + ix);
  }
  int columnOfCell(std::size_t c) const { return static_cast<int>(c % ncx_); }
  /// Which wall cuts column ix: 0 (x = 0), 1 (x = Lx), or -1 for none.
  int wallOfColumn(int ix) const { return channel_.wallOfColumn(ix); }
  int columnOfWall(int wall) const { return channel_.columnOfWall(wall); }
  double fluidFraction(int ix, const GridShift& s) const { return channel_.fluidFraction(ix, s.sx); }

  // ---- the fixed grid ----------------------------------------------------------
  std::size_t fixedCellCount() const { return static_cast<std::size_t>(lx_) * ly_; }
  int fixedColumns() const { return lx_; }
  int fixedRows() const { return ly_; }
  /// The fixed cell of a point inside the box (clamped onto the grid at its edges).
  std::size_t fixedCellOf(double x, double y) const { return fixedCellIn(x, y, lx_, ly_); }
  /// fixedCellOf() on a grid of lx x ly unit cells, from arguments alone (a
  /// loop that stores bytes calls it with locals, which it can vectorise).
  static std::size_t fixedCellIn(double x, double y, int lx, int ly) {
    int ix = static_cast<int>(x), iy = static_cast<int>(y);
    ix = ix < 0 ? 0 : (ix >= lx ? lx - 1 : ix);
    iy = iy < 0 ? 0 : (iy >= ly ? ly - 1 : iy);
    return static_cast<std::size_t>(iy) * static_cast<std::size_t>(lx) + static_cast<std::size_t>(ix);
  }

  // ---- the sorted order --------------------------------------------------------
  /// Re-orders the particle arrays by fixed cell (stable counting sort), and
  /// `ids` (one per particle: an MPI rank's global particle ids) with them.
  void sort(SolventParticles& p, std::vector<std::uint32_t>* ids = nullptr);
  /// After sort(): the particles of fixed cell c are [start[c], start[c + 1]).
  const std::vector<std::uint32_t>& cellStart() const { return start_; }
  /// Scratch bytes the sort holds per particle.
  static constexpr std::size_t sortBytesPerParticle() { return sizeof(double); }
  /// Bytes the sort holds per fixed cell.
  static constexpr std::size_t sortBytesPerCell() { return sizeof(std::uint32_t); }

 private:
  Channel channel_;
  int lx_, ly_, ncx_;
  std::vector<std::uint32_t> start_;
  std::vector<double> scratch_;
};

}  // namespace clogsim
