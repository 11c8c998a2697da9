#pragma once
// The simulation box: Lx x Ly in units of the SRD cell size a0.
// y (the flow direction) is always periodic; x is either bounded by two
// no-slip walls at x = 0 and x = Lx or periodic (a bulk box). Lz > 0 makes
// it the 3-D slot (geometry/Slot.h), Lz cells deep, with walls at z = 0 and
// z = Lz or periodic in z; Lz = 0 is the 2-D capillary.
#include <cmath>

namespace clogsim {

enum class XBoundary { Walls, Periodic };

struct Box {
  int lx = 75;   ///< cells across the capillary (x), a0
  int ly = 450;  ///< cells along the capillary (y, flow direction), a0
  XBoundary xBoundary = XBoundary::Walls;
  int lz = 0;  ///< cells through the depth (z) of a 3-D slot; 0: a 2-D run
  XBoundary zBoundary = XBoundary::Walls;  ///< 3-D only: walls at z = 0 and z = Lz, or periodic

  double widthX() const { return lx; }
  double lengthY() const { return ly; }
  bool walls() const { return xBoundary == XBoundary::Walls; }
  double area() const { return static_cast<double>(lx) * ly; }
  bool threeD() const { return lz > 0; }
  /// Cells of the box: Lx Ly in 2-D, Lx Ly Lz in 3-D.
  double cells() const { return threeD() ? area() * lz : area(); }

  /// Wraps a coordinate into [0, L). Handles one or more periods.
  static double wrap(double u, double L) {
    if (u >= L) {
      u -= L;
      if (u >= L) u -= L * std::floor(u / L);
    } else if (u < 0.0) {
      u += L;
      if (u < 0.0) u -= L * std::floor(u / L);
      if (u >= L) u = 0.0;  // -tiny + L rounds to L
    }
    return u;
  }
  /// Minimum-image separation along a periodic axis of length L:
  /// d - L round(d / L). The common cases |d / L| < 1.5 are branches that
  /// give exactly the same value without a call to round() (it is not
  /// inlined, and this sits in the innermost colloid loops); the commonest,
  /// |d| < 0.49 L, needs no division either (there d / L rounds below 0.5).
  static double minimumImage(double d, double L) {
    if (std::fabs(d) < 0.49 * L) return d;
    const double q = d / L;
    if (q > -0.5 && q < 0.5) return d;
    if (q >= 0.5 && q < 1.5) return d - L;
    if (q <= -0.5 && q > -1.5) return d + L;
    return d - L * std::round(q);
  }
};

}  // namespace clogsim
