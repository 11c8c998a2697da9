#pragma once
// For every fixed unit cell of the solvent's cell list, the colloids whose
// disc of a given radius R overlaps the cell (entries in colloid order). A
// point then meets every colloid within R of it by visiting its own cell's
// list only. Rebuilt at the start of every collision interval with
// R = r_cs + margin + skin (ColloidDynamics.h says why that radius).
#include <cstdint>
#include <vector>

#include "colloids/Colloids.h"
#include "solvent/CellList.h"

namespace clogsim {

class ReachList {
 public:
  explicit ReachList(const CellList& cells) : cells_(cells), start_(cells.fixedCellCount() + 1, 0) {}

  /// Lists every colloid of `c` in the cells its disc of `radius` overlaps.
  void build(const Colloids& c, double radius);
  std::size_t cellOf(double x, double y) const { return cells_.fixedCellOf(x, y); }
  /// Per fixed cell, a lower bound of the distance from any point of the
  /// cell to the centre of a colloid listed there (rounded down to float;
  /// +inf where none is listed; valid after build()). 32 bits, which a
  /// vector unit gathers.
  const float* nearestDistance() const { return nearest_.data(); }
  /// The fixed grid of cellOf(): Lx columns and Ly rows.
  int columns() const { return cells_.fixedColumns(); }
  int rows() const { return cells_.fixedRows(); }
  /// No colloid can reach the cell of (x, y).
  bool none(double x, double y) const {
    const std::size_t k = cells_.fixedCellOf(x, y);
    return start_[k] == start_[k + 1];
  }
  /// f(i, dx, dy, r2) for every colloid i listed in the cell of (x, y), with
  /// (dx, dy) the separation from colloid i to the point.
  template <class F>
  void forEach(const Colloids& c, double x, double y, F&& f) const {
    const Channel& ch = cells_.channel();
    const std::size_t k = cells_.fixedCellOf(x, y);
    for (std::uint32_t e = start_[k]; e < start_[k + 1]; ++e) {
      const std::uint32_t i = entries_[e];
      double dx, dy;
      ch.separation(x, y, c.x[i], c.y[i], dx, dy);
      f(i, dx, dy, dx * dx + dy * dy);
    }
  }

 private:
  const CellList& cells_;
  std::vector<std::uint32_t> start_, entries_, fill_;
  std::vector<float> nearest_;
};

}  // namespace clogsim
