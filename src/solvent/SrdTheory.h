#pragma once
// Analytic transport coefficients of SRD with random grid shift, 2-D first
// (docs/MODEL.md section 3; Kikuchi et al. 2003, Ihle-Kroll, with Poisson-distributed
// cell occupation through the factor M - 1 + exp(-M)), 3-D at the end.
//
//   nu_kin = (kT dt / 2m) [ M / ((M - 1 + e^-M) sin^2 alpha) - 1 ]
//   nu_col = (a0^2 / (12 dt)) (1 - cos alpha) (M - 1 + e^-M) / M
//   D      = (kT dt / 2m) [ 2M / ((1 - cos alpha)(M - 1 + e^-M)) - 1 ]
//
// Units: a0 = 1; M in particles per cell, dt in t0, alpha in radians; nu and
// D in a0^2 / t0; eta = rho nu with rho = M m / a0^2.
#include <cmath>
#include <numbers>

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
/// Velocity memory of one collision under molecular chaos, <v' . v> / <v^2>
///   gamma = 1 - (1 - cos alpha)(M - 1 + e^-M) / M,
/// so that D = (kT dt / m) [1 / (1 - gamma) - 1/2] is selfDiffusion().
inline double velocityMemory(double M, double alpha) {
  return 1.0 - (1.0 - std::cos(alpha)) * poissonFactor(M) / M;
}
/// Mean-square displacement (both components, a0^2) after n streaming steps
/// when successive velocities are correlated as gamma^k (molecular chaos):
///   MSD(n) = 2 (kT/m) dt^2 [n + 2 sum_{k=1}^{n-1} (n - k) gamma^k].
inline double molecularChaosMsd(int n, double M, double kT, double m, double dt, double alpha) {
  const double g = velocityMemory(M, alpha);
  double sum = n, gk = 1.0;
  for (int k = 1; k < n; ++k) sum += 2.0 * (n - k) * (gk *= g);
  return 2.0 * kT / m * dt * dt * sum;
}
/// Amplitude B of the 2-D long-time tail of the velocity autocorrelation,
/// C_x(t) = B / t with B = kT / (8 pi rho (D + nu)) (mode coupling,
/// (d-1)/d (kT/rho) [4 pi (D + nu) t]^(-d/2) at d = 2): the running diffusion
/// coefficient D(t) = int_0^t C_x grows as B ln t, so in 2-D there is no
/// finite long-time D. rho = M m / a0^2; D, nu in a0^2/t0; B in a0^2/t0.
inline double longTimeTailAmplitude2d(double kT, double rho, double D, double nu) {
  return kT / (8.0 * std::numbers::pi * rho * (D + nu));
}
/// Mean free path lambda = dt sqrt(kT/m).
inline double meanFreePath(double kT, double m, double dt) { return dt * std::sqrt(kT / m); }

// 3-D SRD with random shift and a rotation about a random axis (Rotation3.h)
// (Tuezel et al. 2003; Gompper, Ihle, Kroll, Winkler 2009), a0 = 1:
//   nu_kin = (kT dt / 2m) [ 5M / ((M - 1 + e^-M)(2 - cos alpha - cos 2 alpha)) - 1 ]
//   nu_col = (1 / (18 dt)) (1 - cos alpha) (M - 1 + e^-M) / M
//   D      = (kT dt / 2m) [ 3M / ((1 - cos alpha)(M - 1 + e^-M)) - 1 ]
// rho = M m / a0^3.
inline double kinematicViscosityKinetic3d(double M, double kT, double m, double dt, double alpha) {
  return kT * dt / (2.0 * m) * (5.0 * M / (poissonFactor(M) * (2.0 - std::cos(alpha) - std::cos(2.0 * alpha))) - 1.0);
}
inline double kinematicViscosityCollisional3d(double M, double dt, double alpha) {
  return (1.0 - std::cos(alpha)) * poissonFactor(M) / (18.0 * dt * M);
}
inline double kinematicViscosity3d(double M, double kT, double m, double dt, double alpha) {
  return kinematicViscosityKinetic3d(M, kT, m, dt, alpha) + kinematicViscosityCollisional3d(M, dt, alpha);
}
inline double selfDiffusion3d(double M, double kT, double m, double dt, double alpha) {
  return kT * dt / (2.0 * m) * (3.0 * M / ((1.0 - std::cos(alpha)) * poissonFactor(M)) - 1.0);
}
/// Velocity memory of one 3-D collision under molecular chaos, <v' . v> / <v^2>:
/// a uniform axis averages R to (1 + 2 cos alpha)/3 times the identity, so
///   gamma = 1 - (2/3)(1 - cos alpha)(M - 1 + e^-M) / M,
/// and D = (kT dt / m) [1 / (1 - gamma) - 1/2] is selfDiffusion3d().
inline double velocityMemory3d(double M, double alpha) {
  return 1.0 - 2.0 / 3.0 * (1.0 - std::cos(alpha)) * poissonFactor(M) / M;
}

}  // namespace clogsim::srd_theory
