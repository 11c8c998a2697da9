#pragma once
// Deposit bookkeeping: turns colloid positions into bonds,
// clusters and deposits.
//   * bond: two discs closer than the outer half-depth point of the pair well
//     (DoubleYukawa::bondDistance(), e.g. 3.22 a0 for the default shape);
//   * on a wall: immobilised by a sticky wall, or (coated, repulsive) centre
//     closer to the wall than WallPotential::touchDistance();
//   * clusters: connected components of the bond graph (union-find);
//   * deposited: on a wall, or in a cluster that holds a disc on a wall;
//   * coverage: per wall and per segment along y, the fraction of the
//     segment's length shadowed by the diameters of the discs on that wall;
//   * blocked: one cluster holds discs on both walls;
//   * open width: across every cross-section y = const (every 0.1 a0), the
//     widest stretch of x not covered by the chord of a deposited disc (its
//     diameter sigma_cc); the narrowest cross-section's value tells a throat
//     (a gap of many a0 left between deposits) from a plug (bonded discs
//     across the gap leave only the sub-a0 slits between neighbours, about
//     0.3 a0 at the default bond length of 3.3 a0), which k/k0 alone cannot:
//     solvent still seeps through a plug.
#include <cstdint>
#include <vector>

#include "colloids/Colloids.h"
#include "colloids/DoubleYukawa.h"
#include "colloids/WallPotential.h"
#include "colloids/ColloidParams.h"
#include "geometry/Channel.h"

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
  double openWidth = 0.0;  ///< narrowest cross-section: its widest gap between deposits, a0 (box.lx if none)
  std::vector<DepositState> state;        ///< per colloid
  std::vector<int> cluster;               ///< per colloid: component label (smallest index in it)
  std::vector<double> coverageLow, coverageHigh;  ///< per segment, walls at x = 0 and x = Lx
};

class DepositAnalysis {
 public:
  DepositAnalysis(const Channel& channel, const ColloidParams& colloids);
  DepositSummary analyse(const Colloids& c) const;

  /// Cross-sections sampled per a0 along y for the open width.
  static constexpr int kOpenWidthLinesPerA0 = 10;

 private:
  double openWidth(const Colloids& c, const std::vector<DepositState>& state) const;
  Channel channel_;
  int segments_;
  double bondDistance_, touch_;
};

}  // namespace clogsim
