#pragma once
// The clean 3-D slot capillary: steady laminar flow along y in a duct of
// rectangular cross-section 0 < x < Lx, 0 < z < Lz with no-slip walls on all
// four sides, driven by a body force (acceleration) g with kinematic
// viscosity nu, solves  d2u/dx2 + d2u/dz2 = -g / nu,  u = 0 on the walls.
// Its series solution, with a the side the sines run across and b the other
// (k_n = n pi / a, odd n only):
//   u = (4 g a^2 / (nu pi^3)) sum_n n^-3 sin(k_n s) [1 - cosh(k_n (t - b/2)) / cosh(k_n b / 2)]
// (s, t the coordinates along a and b): the slit's parabola g s (a - s) / (2 nu)
// in its sine series, minus the correction that the two other walls bring.
// Averaged over the section:
//   u_mean = (g a^2 / (12 nu)) [1 - (192 a / (pi^5 b)) sum_n tanh(k_n b / 2) / n^5],
// which tends to the slit's g a^2 / (12 nu) as b / a grows. The sines run
// across the shorter side, where the cosh correction decays fastest.
#include <algorithm>
#include <cmath>
#include <numbers>

namespace clogsim::duct_flow {

namespace detail {
/// cosh(p) / cosh(q) for |p| <= q without overflow.
inline double coshRatio(double p, double q) {
  p = std::fabs(p);
  return std::exp(p - q) * (1.0 + std::exp(-2.0 * p)) / (1.0 + std::exp(-2.0 * q));
}
inline constexpr int kMaxTerms = 4001;  // odd n up to this: within ~1e-8 of the mean velocity next to a wall
}  // namespace detail

/// Mean velocity of the clean duct, a0/t0.
inline double meanVelocity(double lx, double lz, double g, double nu) {
  const double a = std::min(lx, lz), b = std::max(lx, lz), pi = std::numbers::pi;
  double sum = 0.0;
  for (int n = 1; n <= 99; n += 2) sum += std::tanh(n * pi * b / (2.0 * a)) / std::pow(n, 5);
  return g * a * a / (12.0 * nu) * (1.0 - 192.0 * a / (std::pow(pi, 5) * b) * sum);
}

/// Velocity at (x, z) of the clean duct, a0/t0 (0 outside the section).
inline double velocity(double x, double z, double lx, double lz, double g, double nu) {
  if (x <= 0.0 || x >= lx || z <= 0.0 || z >= lz) return 0.0;
  // s runs across the shorter side a, t along the longer b.
  const bool xShort = lx <= lz;
  const double a = xShort ? lx : lz, b = xShort ? lz : lx, s = xShort ? x : z, t = xShort ? z : x;
  const double pi = std::numbers::pi;
  // The slit's parabola in closed form, minus the correction series, whose
  // terms fall off as exp(-k_n d), d the distance to the nearer of the
  // walls at t = 0 and t = b: only close to those does it need many terms.
  double correction = 0.0;
  for (int n = 1; n <= detail::kMaxTerms; n += 2) {
    const double k = n * pi / a;
    const double wall = detail::coshRatio(k * (t - 0.5 * b), 0.5 * k * b) / (static_cast<double>(n) * n * n);
    correction += std::sin(k * s) * wall;
    if (wall < 1e-18) break;
  }
  return g * s * (a - s) / (2.0 * nu) - 4.0 * g * a * a / (nu * pi * pi * pi) * correction;
}

/// The body force that gives the clean duct the mean velocity v, a0/t0^2.
inline double bodyForceFor(double meanVelocityWanted, double lx, double lz, double nu) {
  return meanVelocityWanted / meanVelocity(lx, lz, 1.0, nu);
}

/// Centre velocity over mean velocity (3/2 for a slit, 2.096 for a square).
inline double peakToMean(double lx, double lz) {
  return velocity(0.5 * lx, 0.5 * lz, lx, lz, 1.0, 1.0) / meanVelocity(lx, lz, 1.0, 1.0);
}

}  // namespace clogsim::duct_flow
