#pragma once
// Streaming of SRD particles over one collision interval with a constant body
// force g along +y:
//   r += v dt + g dt^2 / 2 (y only),   v_y += g dt.
// A particle that crosses a wall is bounced back: at the crossing time both
// velocity components are reversed and the rest of the interval is streamed
// (no slip on average). Where the walls are, and the periodic wrap of the
// other axes, is the channel's business (geometry/Channel.h); this is the
// solvent's view of it.
#include "geometry/Channel.h"

namespace clogsim {

struct StreamParams {
  double dt;  ///< streaming time, t0
  double g;   ///< acceleration along +y, a0/t0^2
};

/// Streams one particle in place. Inlined: this is the innermost loop.
inline void streamParticle(double& x, double& y, double& vx, double& vy, const Channel& channel,
                           const StreamParams& p) {
  channel.stream(x, y, vx, vy, p.dt, p.g);
}

}  // namespace clogsim
