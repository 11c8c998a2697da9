#pragma once
// Deposit map: which part of each unit cell of the box is covered
// by discs, for the deposits/ VTK series. The grid is the solvent's
// unshifted one, Lx x Ly cells of 1 a0 (cell (i, j) covers [i, i+1) x
// [j, j+1), index i + Lx j). Each cell is sampled at kSub x kSub sub-points
// (centres of a regular sub-grid, so the area resolution is 1/kSub^2 of a
// cell); a sub-point is covered if it lies within a disc's radius of its
// centre (minimum image along y, and along x without walls). Overlapping
// discs count once.
//   occupancy           area fraction covered by deposited discs (on a wall
//                       or in a cluster connected to one: DepositAnalysis)
//   colloid_occupancy   area fraction covered by any disc
#include <vector>

#include "colloids/Colloids.h"
#include "deposits/DepositAnalysis.h"
#include "core/Box.h"

namespace clogsim {

struct DepositMapFields {
  int nx = 0, ny = 0;
  std::vector<double> occupancy;         ///< deposited discs, area fraction of the cell
  std::vector<double> colloidOccupancy;  ///< all discs, area fraction of the cell
};

class DepositMap {
 public:
  static constexpr int kSub = 8;  ///< sub-points per a0 along each axis
  explicit DepositMap(const Channel& channel) : channel_(channel) {}
  DepositMapFields compute(const Colloids& c, const DepositSummary& d) const;

 private:
  Channel channel_;
};

}  // namespace clogsim
