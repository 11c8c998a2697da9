#pragma once
// Deposit bookkeeping (issue 3): turns colloid positions into bonds,
// clusters and deposits.
//   * bond: two discs closer than the outer half-depth point of the pair well
//     (DoubleYukawa::bondDistance(), e.g. 3.22 a0 for the default shape);
//   * on a wall: immobilised by a sticky wall, or (coated, repulsive) centre
//     closer to the wall than WallPotential::touchDistance();
//   * clusters: connected components of the bond graph (union-find);
//   * deposited: on a wall, or in a cluster that holds a disc on a wall;
//   * coverage: per wall and per segment along y, the fraction of the
//     segment's length shadowed by the diameters of the discs on that wall;
//   * blocked: one cluster holds discs on both walls.
#include <cstdint>
#include <vector>

#include "colloids/Colloids.h"
#include "colloids/DoubleYukawa.h"
#include "colloids/WallPotential.h"
#include "io/Config.h"

namespace clogsim {

/// Per-colloid deposit state.
enum class DepositState : std::uint8_t { Free = 0, OnWall = 1, InDeposit = 2 };

struct DepositSummary {
  int bonds = 0;
  int clusters = 0;        ///< connected components (single discs included)
  int largestCluster = 0;  ///< discs in the largest component
  int onWall = 0;          ///< discs touching a wall
  int deposited = 0;       ///< on a wall or connected to one
  int free = 0;            ///< the rest
  bool blocked = false;    ///< a cluster touches both walls
  std::vector<DepositState> state;        ///< per colloid
  std::vector<int> cluster;               ///< per colloid: component label (smallest index in it)
  std::vector<double> coverageLow, coverageHigh;  ///< per segment, walls at x = 0 and x = Lx
};

class DepositAnalysis {
 public:
  explicit DepositAnalysis(const Config& config);
  DepositSummary analyse(const Colloids& c) const;

 private:
  Box box_;
  int segments_;
  double bondDistance_, touch_;
};

}  // namespace clogsim
