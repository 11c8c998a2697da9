#include "colloids/DoubleYukawa.h"

#include <string>

namespace clogsim {

DoubleYukawa::DoubleYukawa(double sigma, double rMin, double kR, double kA, double cutoff, double depth)
    : sigma_(sigma), rm_(rMin), kR_(kR), kA_(kA), rc_(cutoff), rc2_(cutoff * cutoff) {
  if (!(kA > 0.0 && kR > kA))
    throw std::invalid_argument("the double-Yukawa shape has no minimum: it needs k_R > k_A > 0 (k_R = " +
                                std::to_string(kR) + ", k_A = " + std::to_string(kA) + ")");
  if (!(rMin > 0.0 && rMin < cutoff))
    throw std::invalid_argument("the double-Yukawa minimum r_m = " + std::to_string(rMin) +
                                " must lie inside the cut-off " + std::to_string(cutoff));
  auto a = [&](double r) { return (sigma / r) * std::exp(-kR * (r - sigma)); };
  auto b = [&](double r) { return (sigma / r) * std::exp(-kA * (r - sigma)); };
  auto da = [&](double r) { return -a(r) * (1.0 / r + kR); };  // a'(r)
  auto db = [&](double r) { return -b(r) * (1.0 / r + kA); };
  // Shifted-force parts A(r) = a(r) - a(rc) - (r - rc) a'(rc), B likewise.
  auto A = [&](double r) { return a(r) - a(cutoff) - (r - cutoff) * da(cutoff); };
  auto B = [&](double r) { return b(r) - b(cutoff) - (r - cutoff) * db(cutoff); };
  const double ratio = (da(rMin) - da(cutoff)) / (db(rMin) - db(cutoff));  // eps_A / eps_R from phi'(r_m) = 0
  const double bracket = A(rMin) - ratio * B(rMin);                       // phi(r_m) / eps_R
  if (!(ratio > 0.0 && bracket < 0.0))
    throw std::invalid_argument("the double-Yukawa shape has no well once cut at " + std::to_string(cutoff) +
                                ": move r_m inwards or raise the cut-off");
  epsR_ = -depth / bracket;
  epsA_ = ratio * epsR_;
  shift_ = raw(cutoff);
  forceCut_ = -(epsR_ * da(cutoff) - epsA_ * db(cutoff));
  // phi''(r_m) = eps_R a''(r_m) - eps_A b''(r_m) must be positive: a minimum, not a maximum.
  auto d2 = [&](double r, double k) { return (k * k + 2.0 * k / r + 2.0 / (r * r)); };  // a''/a for a = e^{-k(r-s)} s/r
  if (!(epsR_ * a(rMin) * d2(rMin, kR) - epsA_ * b(rMin) * d2(rMin, kA) > 0.0))
    throw std::invalid_argument("the double-Yukawa shape has a maximum, not a minimum, at r_m = " + std::to_string(rMin));
  // Outer half-depth point, by bisection on (r_m, r_c) where phi rises monotonically.
  double lo = rMin, hi = cutoff;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (energy(mid) < -0.5 * depth ? lo : hi) = mid;
  }
  rBond_ = 0.5 * (lo + hi);
}

DoubleYukawa pairPotential(const ColloidParams& p) {
  return DoubleYukawa(p.diameter, p.diameter + p.wellGap, p.kRepulsive, p.kAttractive, p.cutoff, p.epsCC);
}

}  // namespace clogsim
