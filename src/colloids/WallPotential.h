#pragma once
// Colloid-wall interaction for a disc whose centre is at distance h from a
// wall (x = 0 or x = Lx), as selected by WallMode:
//   * repulsive and sticky: the 48-24 repulsion of SolventRepulsion with
//     s = R (the disc radius) and eps = eps_cs, so the wall is felt once
//     h < 2^(1/24) R; a sticky wall in addition immobilises a disc as soon as
//     it touches, i.e. h < touchDistance() (the start of the repulsion);
//   * coated: the mirror image of the pair potential, phi_cw(h) = phi_cc(2h),
//     so the wall has the pair well (depth eps_cc at h = r_m / 2).
// Units: h in a0, energies in kT, forces in kT/a0 (along +h, away from the wall).
#include "colloids/ColloidParams.h"
#include "colloids/DoubleYukawa.h"
#include "colloids/SolventRepulsion.h"

namespace clogsim {

class WallPotential {
 public:
  WallPotential(WallMode mode, double radius, double epsRepulsion, const DoubleYukawa& pair)
      : mode_(mode), rep_(epsRepulsion, radius), pair_(pair) {}
  WallMode mode() const { return mode_; }
  /// Centre distance below which a disc touches the wall (sticky capture, bookkeeping).
  double touchDistance() const {
    return mode_ == WallMode::Coated ? 0.5 * pair_.bondDistance() : rep_.reach();
  }
  /// Range of the wall force.
  double reach() const { return mode_ == WallMode::Coated ? 0.5 * pair_.cutoff() : rep_.reach(); }
  double energy(double h) const {
    return mode_ == WallMode::Coated ? pair_.energy(2.0 * h) : rep_.energy(h * h);
  }
  /// -dphi/dh: the force pushing the disc away from the wall.
  double force(double h) const {
    if (mode_ == WallMode::Coated) return 2.0 * pair_.forceOverR(4.0 * h * h) * 2.0 * h;
    return rep_.forceOverR(h * h) * h;
  }

 private:
  WallMode mode_;
  SolventRepulsion rep_;
  DoubleYukawa pair_;
};

}  // namespace clogsim
