#pragma once
// Colloid-colloid pair potential: a double Yukawa (screened Coulomb) with a
// narrow attractive well near contact (docs/MODEL.md section 3),
//   u(r)   = eps_R (sigma/r) exp(-k_R (r - sigma)) - eps_A (sigma/r) exp(-k_A (r - sigma)),
//   phi(r) = u(r) - u(r_c) - (r - r_c) u'(r_c)   for r < r_c, 0 beyond:
// cut at r_c and shifted so that both the energy and the force go to zero
// there ("shifted force"). A plain energy shift would leave a force step of
// 0.04 kT/a0 at r_c (eps_cc = 20), and every pair crossing r_c would kick the
// total energy by up to F_c v dt_MD: over 1e5 MD steps that random walk was
// the larger part of the colloids' energy drift. The shape (minimum position
// r_m, ranges 1/k_R, 1/k_A with k_R > k_A) is fixed; the amplitudes are linear
// in the depth and are solved from
//   phi'(r_m) = 0,   phi(r_m) = -eps,
// so the minimum of the cut-and-shifted potential is exactly -eps.
// With a(r) = (sigma/r) e^{-k_R (r - sigma)}, b(r) likewise with k_A, and
// A(r) = a(r) - a(r_c) - (r - r_c) a'(r_c) (B likewise): phi' = 0 gives
// eps_A = eps_R (a'(r_m) - a'(r_c)) / (b'(r_m) - b'(r_c)); the depth
// condition then fixes eps_R. There is a minimum only when k_R > k_A > 0,
// r_m < r_c and the stationary point is a minimum: otherwise the
// constructor throws.
// Units: r in a0, eps in kT, k in 1/a0; force in kT/a0.
#include <cmath>
#include <stdexcept>

#include "colloids/ColloidParams.h"

namespace clogsim {

class DoubleYukawa {
 public:
  /// sigma: contact distance; rMin: position of the minimum; depth: eps (> 0).
  DoubleYukawa(double sigma, double rMin, double kR, double kA, double cutoff, double depth);

  double sigma() const { return sigma_; }
  double cutoff() const { return rc_; }
  double rMin() const { return rm_; }
  double epsR() const { return epsR_; }
  double epsA() const { return epsA_; }
  double shift() const { return shift_; }
  /// -u'(r_c): the force the unshifted potential would have at the cut-off, kT/a0.
  double forceShift() const { return forceCut_; }
  /// Outer distance where phi = -eps/2: pairs closer than this are bonded.
  double bondDistance() const { return rBond_; }

  /// phi(r), kT; zero beyond the cut-off.
  double energy(double r) const {
    if (r >= rc_) return 0.0;
    return raw(r) - shift_ + (r - rc_) * forceCut_;
  }
  /// -dphi/dr divided by r (kT/a0^2), for f_vec = forceOverR * r_vec; 0 beyond the cut-off.
  double forceOverR(double r2) const {
    if (r2 >= rc2_) return 0.0;
    const double r = std::sqrt(r2), inv = 1.0 / r;
    const double a = epsR_ * sigma_ * inv * std::exp(-kR_ * (r - sigma_));
    const double b = epsA_ * sigma_ * inv * std::exp(-kA_ * (r - sigma_));
    // -dphi/dr = -u'(r) + u'(r_c), -u' = a (1/r + k_R) - b (1/r + k_A)
    return (a * (inv + kR_) - b * (inv + kA_) - forceCut_) * inv;
  }

 private:
  double raw(double r) const {
    return (sigma_ / r) * (epsR_ * std::exp(-kR_ * (r - sigma_)) - epsA_ * std::exp(-kA_ * (r - sigma_)));
  }
  double sigma_, rm_, kR_, kA_, rc_, rc2_;
  double epsR_ = 0, epsA_ = 0, shift_ = 0, forceCut_ = 0, rBond_ = 0;
};

/// The pair potential of colloids.*: the well of depth eps_cc at sigma +
/// well_gap with the ranges k_R, k_A, shifted to zero force at the cut-off.
/// Throws std::invalid_argument if that shape has no minimum.
DoubleYukawa pairPotential(const ColloidParams& p);

}  // namespace clogsim
