#pragma once
// The colloids' own forces, the "fast" ones of the r-RESPA split
// (ColloidDynamics.h): the double-Yukawa pair force between every two discs
// closer than the cut-off, the wall force of each disc on each wall, and an
// optional constant external force along +y. Pairs are found with linked
// cells of side >= the cut-off (brute force in boxes under 3 cells long);
// every pair is visited from both ends, each end adding its own force, so
// that f_ji = -f_ij exactly and the sum over discs is a fixed order.
#include <vector>

#include "colloids/Colloids.h"
#include "colloids/DoubleYukawa.h"
#include "colloids/WallPotential.h"
#include "geometry/Channel.h"

namespace clogsim {

class PairForces {
 public:
  PairForces(const Channel& channel, const DoubleYukawa& pair, const WallPotential& wall, double externalForce);

  /// Sets fx, fy (kT/a0) to the fast forces on every disc of `c`.
  void compute(const Colloids& c, std::vector<double>& fx, std::vector<double>& fy);
  /// Pair and wall potential energy of `c`, kT (all pairs: for tests and diagnostics).
  double energy(const Colloids& c) const;
  /// Whether the linked cells are in use (else brute force).
  bool linkedCells() const { return !brute_; }

 private:
  void pairs(const Colloids& c, std::vector<double>& fx, std::vector<double>& fy);
  Channel channel_;
  DoubleYukawa pair_;
  WallPotential wall_;
  double externalForce_;
  int ccx_ = 1, ccy_ = 1;
  bool brute_ = true;
  std::vector<int> head_, next_;
};

}  // namespace clogsim
