#pragma once
// The spheres' own forces, the "fast" ones of the r-RESPA split
// (SphereDynamics.h): the double-Yukawa pair force between every two spheres
// closer than the cut-off, the wall force of each walled side of the slot
// (x = 0, Lx and z = 0, Lz) on each sphere, and an optional constant force
// along +y. Pairs are found in linked cells of side >= the cut-off (every
// pair when the slot is under 3 such cells along an axis); each pair is
// visited from both ends, each end adding its own force, so f_ji = -f_ij
// exactly and every sum runs in a fixed order.
#include <vector>

#include "colloids/DoubleYukawa.h"
#include "colloids/Spheres.h"
#include "colloids/WallPotential.h"
#include "geometry/Slot.h"

namespace clogsim {

class SphereForces {
 public:
  SphereForces(const Slot& slot, const DoubleYukawa& pair, const WallPotential& wall, double externalForce);

  /// Sets fx, fy, fz (kT/a0) to the fast forces on every sphere of `s`.
  void compute(const Spheres& s, std::vector<double>& fx, std::vector<double>& fy, std::vector<double>& fz);
  /// Pair and wall potential energy, kT (every pair: for tests and diagnostics).
  double energy(const Spheres& s) const;
  bool linkedCells() const { return !brute_; }

 private:
  void pairs(const Spheres& s, std::vector<double>& fx, std::vector<double>& fy, std::vector<double>& fz);
  template <class F>
  void forEachNeighbourCell(int cx, int cy, int cz, F&& f) const;
  Slot slot_;
  DoubleYukawa pair_;
  WallPotential wall_;
  double externalForce_;
  int nc_[3] = {1, 1, 1};
  bool brute_ = true;
  std::vector<int> head_, next_;
};

}  // namespace clogsim
