#pragma once
// Streaming of SRD particles over one collision interval with a constant body
// force g along +y:
//   r += v dt + g dt^2 / 2 (y only),   v_y += g dt.
// A particle that crosses a wall (x = 0 or x = Lx) is bounced back: at the
// crossing time both velocity components are reversed and the rest of the
// interval is streamed (no slip on average). y is periodic; x is periodic
// when the box has no walls.
#include "core/Box.h"

namespace clogsim {

struct StreamParams {
  double dt;  ///< streaming time, t0
  double g;   ///< acceleration along +y, a0/t0^2
};

/// Streams one particle in place. Inlined: this is the innermost loop.
inline void streamParticle(double& x, double& y, double& vx, double& vy, const Box& box,
                           const StreamParams& p) {
  const double L = box.lx;
  double t = p.dt;
  double xn = x + vx * t;
  if (box.walls()) {
    // At most a few reflections: a particle never crosses the channel in dt.
    while (xn < 0.0 || xn > L) {
      const double xw = xn < 0.0 ? 0.0 : L;
      const double tc = (xw - x) / vx;  // time to reach the wall, in (0, t]
      y += vy * tc + 0.5 * p.g * tc * tc;
      vy += p.g * tc;
      x = xw;
      vx = -vx;
      vy = -vy;
      t -= tc;
      xn = x + vx * t;
    }
    x = xn;
  } else {
    x = Box::wrap(xn, L);
  }
  y = Box::wrap(y + vy * t + 0.5 * p.g * t * t, box.ly);
  vy += p.g * t;
}

}  // namespace clogsim
