#pragma once
// Deposit bookkeeping of the spheres of a 3-D slot, the counterpart of
// DepositAnalysis.h:
//   * bond: two spheres closer than the outer half-depth point of the pair
//     well (DoubleYukawa::bondDistance());
//   * on a wall: immobilised by a sticky wall, or centre closer to a walled
//     side than WallPotential::touchDistance(); each sphere on a wall is
//     counted on the side(s) it touches (x = 0, x = Lx, z = 0, z = Lz: walls
//     0 to 3), a sticky-bound one on its nearest walled side;
//   * clusters: connected components of the bond graph (union-find);
//   * deposited: on a wall, or in a cluster that holds a sphere on a wall;
//   * blocked: one cluster touches every walled side of the slot (both x
//     walls, and both z walls when z has walls): a connected deposit that
//     spans the whole cross-section;
//   * open fraction: the cross-sections y = const (every 0.5 a0) rasterised
//     at 0.25 a0, each deposited sphere covering the disc it cuts from the
//     section; the narrowest section's uncovered fraction of its area (1 with
//     no deposit). It tells a plugged section from a partly covered one, which
//     the topological "blocked" does not;
//   * coverage: per wall and per segment along y, the fraction of the wall's
//     area in the segment shadowed by the spheres on that wall (each a disc
//     of its radius projected onto the wall, rasterised at 0.25 a0).
#include <array>
#include <vector>

#include "colloids/ColloidParams.h"
#include "colloids/Spheres.h"
#include "deposits/DepositAnalysis.h"
#include "geometry/Slot.h"

namespace clogsim {

struct SphereDepositSummary {
  int bonds = 0, clusters = 0, largestCluster = 0, onWall = 0, deposited = 0, free = 0;
  std::array<int, 4> perWall{0, 0, 0, 0};  ///< spheres on x = 0, x = Lx, z = 0, z = Lz
  bool blocked = false;
  double openFraction = 1.0;  ///< narrowest cross-section's uncovered fraction
  double narrowestY = 0.0;    ///< where it is, a0
  std::vector<DepositState> state;  ///< per sphere
  std::vector<int> cluster;         ///< per sphere: component label (smallest index in it)
  std::array<std::vector<double>, 4> coverage;  ///< per walled side, per segment along y (empty: no wall there)
};

class SphereDeposits {
 public:
  SphereDeposits(const Slot& slot, const ColloidParams& colloids);
  SphereDepositSummary analyse(const Spheres& s) const;

  static constexpr double kSectionSpacing = 0.5;  ///< a0 between the cross-sections of the open fraction
  static constexpr double kPixel = 0.25;          ///< a0, raster of the sections and of the walls

 private:
  /// Which walled sides sphere i touches (bits 0-3).
  unsigned wallSides(const Spheres& s, std::size_t i) const;
  void openFraction(const Spheres& s, SphereDepositSummary& d) const;
  void coverage(const Spheres& s, const std::vector<unsigned>& sides, SphereDepositSummary& d) const;
  Slot slot_;
  int segments_;
  double bondDistance_, touch_;
};

}  // namespace clogsim
