#pragma once
// Virtual wall particles (Lamura et al. 2001; SPEC section 3): a cell cut by
// a wall that holds n < M real particles is topped up with M - n virtual
// particles moving with the wall. Only their summed momentum matters for the
// collision; it is Gaussian with mean (M - n) m u_wall and variance
// (M - n) m kT per component.
//
// Measured consequence (tests/test_physics_solvent.cpp): in the collision-
// dominated regime of the study (lambda = 0.1 a0) the walls are not exactly
// no-slip; Poiseuille flow shows a slip length of about 0.2 a0, i.e. a wall
// velocity of 4b/W of the centre line (1 % in the 75-cell capillary, 2.7 %
// at W = 30). Virtual particles at rest stand for wall fluid at rest, where
// the mirror image of a sheared flow would move backwards, so the wall cell
// transfers less stress than a bulk cell would (a0/6 by that estimate).
#include <cmath>

#include "core/Random.h"

namespace clogsim {

struct VirtualFill {
  double count = 0.0;   ///< number of virtual particles (may be fractional when M is)
  double px = 0.0, py = 0.0;  ///< their summed momentum, m a0/t0
};

/// Draws the virtual particles of one wall-cut cell holding n real particles.
inline VirtualFill fillWallCell(double n, double M, double m, double kT, double uWallY, Rng& rng) {
  VirtualFill f;
  if (n >= M || n <= 0.0) return f;  // full cells need nothing; empty cells have nobody to collide
  f.count = M - n;
  const double sd = std::sqrt(f.count * m * kT);
  f.px = sd * rng.normal();
  f.py = f.count * m * uWallY + sd * rng.normal();
  return f;
}

}  // namespace clogsim
