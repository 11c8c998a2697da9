#pragma once
// Simulation units (docs/MODEL.md section 3): SRD cell size a0 = 1, solvent particle
// mass m = 1, thermal energy kT = 1; time unit t0 = a0 sqrt(m / kT).
// Quantities carry these units unless a name says otherwise.
#include <cmath>
#include <numbers>

namespace clogsim::units {

inline constexpr double pi = std::numbers::pi;
inline double degToRad(double deg) { return deg * pi / 180.0; }

}  // namespace clogsim::units
