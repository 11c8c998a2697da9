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
  const double ratio = (1.0 + kR * rMin) / (1.0 + kA * rMin);  // Y / X from phi'(r_m) = 0
  // Shifted depth: X [1 - a(rc)/a(rm)] - Y [1 - b(rc)/b(rm)] = -depth.
  const double bracket = (1.0 - a(cutoff) / a(rMin)) - ratio * (1.0 - b(cutoff) / b(rMin));
  if (!(bracket < 0.0))
    throw std::invalid_argument("the double-Yukawa shape has no well once cut at " + std::to_string(cutoff) +
                                ": move r_m inwards or raise the cut-off");
  const double X = -depth / bracket, Y = ratio * X;
  epsR_ = X / a(rMin);
  epsA_ = Y / b(rMin);
  shift_ = raw(cutoff);
  // Outer half-depth point, by bisection on (r_m, r_c) where phi rises monotonically.
  double lo = rMin, hi = cutoff;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (energy(mid) < -0.5 * depth ? lo : hi) = mid;
  }
  rBond_ = 0.5 * (lo + hi);
}

}  // namespace clogsim
