#pragma once
// Analytic transport coefficients of 2-D SRD with random grid shift
// (SPEC section 3; Kikuchi et al. 2003, Ihle-Kroll, with Poisson-distributed
// cell occupation through the factor M - 1 + exp(-M)).
//
//   nu_kin = (kT dt / 2m) [ M / ((M - 1 + e^-M) sin^2 alpha) - 1 ]
//   nu_col = (a0^2 / (12 dt)) (1 - cos alpha) (M - 1 + e^-M) / M
//   D      = (kT dt / 2m) [ 2M / ((1 - cos alpha)(M - 1 + e^-M)) - 1 ]
//
// Units: a0 = 1; M in particles per cell, dt in t0, alpha in radians; nu and
// D in a0^2 / t0; eta = rho nu with rho = M m / a0^2.
#include <cmath>

namespace clogsim::srd_theory {

inline double poissonFactor(double M) { return M - 1.0 + std::exp(-M); }

inline double kinematicViscosityKinetic(double M, double kT, double m, double dt, double alpha) {
  const double s = std::sin(alpha);
  return kT * dt / (2.0 * m) * (M / (poissonFactor(M) * s * s) - 1.0);
}
inline double kinematicViscosityCollisional(double M, double dt, double alpha) {
  return (1.0 - std::cos(alpha)) * poissonFactor(M) / (12.0 * dt * M);
}
inline double kinematicViscosity(double M, double kT, double m, double dt, double alpha) {
  return kinematicViscosityKinetic(M, kT, m, dt, alpha) + kinematicViscosityCollisional(M, dt, alpha);
}
inline double dynamicViscosity(double M, double kT, double m, double dt, double alpha) {
  return M * m * kinematicViscosity(M, kT, m, dt, alpha);
}
inline double selfDiffusion(double M, double kT, double m, double dt, double alpha) {
  return kT * dt / (2.0 * m) * (2.0 * M / ((1.0 - std::cos(alpha)) * poissonFactor(M)) - 1.0);
}
/// Mean free path lambda = dt sqrt(kT/m).
inline double meanFreePath(double kT, double m, double dt) { return dt * std::sqrt(kT / m); }

}  // namespace clogsim::srd_theory
