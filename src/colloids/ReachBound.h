#pragma once
// The near test's cheap pass (ColloidDynamics::markNear, SphereDynamics::
// collectNear). The reach lists keep, per fixed cell, a lower bound D of the
// distance from any point of the cell to the centre of a colloid listed
// there; a particle can come within its reach r_cs + margin + |v| dt +
// |g| dt^2 / 2 of one only if t = D - r_cs - margin - |g| dt^2 / 2 is below
// |v| dt, that is t < 0 or t^2 < v^2 dt^2 (no square root in the pass).
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace clogsim::reachbound {

/// Every bound shrinks by this before each rounding to float (relative
/// error 6e-8), so that it stays a lower bound.
inline constexpr double kDown = 1.0 - 1e-6;

/// Start of a build: no colloid near any of `cells` cells.
inline void clear(std::vector<float>& bound, std::size_t cells) {
  bound.assign(cells, std::numeric_limits<float>::infinity());
}
/// A colloid's squared distance d2 to the cell (during the build, the bounds hold squares).
inline void include(float& bound2, double d2) {
  const float b = static_cast<float>(d2 * kDown);
  if (b < bound2) bound2 = b;
}
/// End of a build: the squares become distances (vectorised; sqrt(inf) = inf).
inline void finish(std::vector<float>& bound) {
  for (float& d : bound) d = std::sqrt(d) * static_cast<float>(kDown);
}

/// r_cs + margin + |g| dt^2 / 2, and a hair for the rounding of t.
inline double offset(double reach, double margin, double g, double dt) {
  return reach + margin + 0.5 * std::fabs(g) * dt * dt + 1e-9;
}
/// Whether a particle with v^2 dt^2 = v2dt2 in a cell of bound D may reach a colloid listed there.
inline bool mayReach(float bound, double offset, double v2dt2) {
  const double t = static_cast<double>(bound) - offset;
  return (t < 0.0) | (t * t < v2dt2);
}

}  // namespace clogsim::reachbound
