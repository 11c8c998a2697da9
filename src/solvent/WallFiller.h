#pragma once
// Virtual wall particles (Lamura et al. 2001; docs/MODEL.md section 3): a cell cut by
// a wall that holds n < M real particles is topped up with M - n virtual
// particles moving with the wall. Only their summed momentum matters for the
// collision; it is Gaussian with mean (M - n) m u_wall and variance
// (M - n) m kT per component.
//
// Two rules for that mean (solvent.wall_fill):
//  * rest (Lamura et al.'s): mean (M - n) m u_wall. Measured in Poiseuille flow at
//    the study's lambda = 0.1 a0 it leaves a slip length of about 0.2 a0
//    (4 % of the centre line at W = 20, 1 % at W = 75): fluid at rest behind
//    the wall is not the mirror image of a sheared flow, which moves
//    backwards there, so a wall-cut cell transfers less stress than a bulk
//    cell would (a0/6 by that estimate).
//  * mirror (default): the virtual particles move as the mirror image of the
//    fluid in front of the wall, mean (M - n) m (2 u_wall - u_near), where
//    u_near is the mean velocity of the real particles in the wall-cut cells
//    of the neighbouring rows (own row left out, so it does not feed back on
//    itself). The thermal noise of u_near is taken off the virtual particles'
//    own noise so that their momentum keeps the variance (M - n) m kT. The
//    measured slip is below 0.5 % at W = 20.
#include <algorithm>
#include <cmath>

#include "core/Random.h"

namespace clogsim {

struct VirtualFill {
  double count = 0.0;   ///< number of virtual particles (may be fractional when M is)
  double px = 0.0, py = 0.0;  ///< their summed momentum, m a0/t0
};

/// The fluid in front of a stretch of wall: mean velocity of `count` real
/// particles in the wall-cut cells of the neighbouring rows.
struct WallReference {
  double ux = 0.0, uy = 0.0;  ///< a0/t0
  double count = 0.0;
};

/// Rows on each side of a row whose wall cells give its mirror reference:
/// solvent.wall_mirror_rows, fewer in a box under 2 rows + 1 long (each row
/// counted at most once).
inline int mirrorRowsUsed(int wallMirrorRows, int rows) { return std::min(wallMirrorRows, (rows - 1) / 2); }

/// Draws the virtual particles of one wall-cut cell holding n real particles;
/// with `mirror`, they move as the mirror image of that reference fluid.
inline VirtualFill fillWallCell(double n, double M, double m, double kT, double uWallY, Rng& rng,
                                const WallReference* mirror = nullptr) {
  VirtualFill f;
  if (n >= M || n <= 0.0) return f;  // full cells need nothing; empty cells have nobody to collide
  f.count = M - n;
  double sd = std::sqrt(f.count * m * kT);
  double mx = 0.0, my = uWallY;  // mean velocity of the virtual particles
  if (mirror && mirror->count > 0.0) {
    mx = -mirror->ux;
    my = 2.0 * uWallY - mirror->uy;
    sd *= std::sqrt(std::max(0.0, 1.0 - f.count / mirror->count));
  }
  f.px = f.count * m * mx + sd * rng.normal();
  f.py = f.count * m * my + sd * rng.normal();
  return f;
}

/// The 3-D slot's virtual particles of one wall-cut cell (Srd3d.h): the same
/// rule with three components; the walls are at rest, so the mirror image of
/// the reference fluid moves at -u_near in every component.
struct VirtualFill3 {
  double count = 0.0;
  double px = 0.0, py = 0.0, pz = 0.0;  ///< summed momentum, m a0/t0
};
struct WallReference3 {
  double ux = 0.0, uy = 0.0, uz = 0.0;  ///< a0/t0
  double count = 0.0;
};
inline VirtualFill3 fillWallCell3(double n, double M, double m, double kT, Rng& rng,
                                  const WallReference3* mirror = nullptr) {
  VirtualFill3 f;
  if (n >= M || n <= 0.0) return f;
  f.count = M - n;
  double sd = std::sqrt(f.count * m * kT);
  double mx = 0.0, my = 0.0, mz = 0.0;
  if (mirror && mirror->count > 0.0) {
    mx = -mirror->ux;
    my = -mirror->uy;
    mz = -mirror->uz;
    sd *= std::sqrt(std::max(0.0, 1.0 - f.count / mirror->count));
  }
  f.px = f.count * m * mx + sd * rng.normal();
  f.py = f.count * m * my + sd * rng.normal();
  f.pz = f.count * m * mz + sd * rng.normal();
  return f;
}

}  // namespace clogsim
