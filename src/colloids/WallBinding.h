#pragma once
// The sticky wall's rule for the MD. A free disc whose centre comes within the
// touch distance of a wall (WallPotential::touchDistance) is bound for good:
// its state becomes Wall, attachStep the MD step, and the wall takes its
// normal momentum (v_x = 0). What a bound disc may do after that is the
// reading of "an infinitely deep well" (colloids.wall):
//   * sticky: immobilised, v = 0 and never moved again;
//   * sticky_sliding: held at its x, free along the wall: the y components of
//     every force still act on it and it drifts.
// Coated and repulsive walls bind nothing; their discs stay free.
#include <cstdint>

#include "colloids/ColloidParams.h"
#include "colloids/Colloids.h"
#include "geometry/Channel.h"

namespace clogsim {

class WallBinding {
 public:
  /// How a disc moves in the MD.
  enum class Motion { Free, AlongWall, Fixed };

  WallBinding(const Channel& channel, WallMode mode, double touchDistance)
      : channel_(channel),
        binds_(channel.walls() && (mode == WallMode::Sticky || mode == WallMode::StickySliding)),
        slides_(channel.walls() && mode == WallMode::StickySliding),
        touch_(touchDistance) {}

  bool slides() const { return slides_; }

  /// Binds disc i if it is free and touches a wall; `when`: the MD step it happens at.
  void capture(Colloids& c, std::size_t i, std::int64_t when) const {
    if (!binds_ || c.state[i] != ColloidState::Free) return;
    if (channel_.wallDistance(c.x[i], 0) < touch_ || channel_.wallDistance(c.x[i], 1) < touch_) {
      c.state[i] = ColloidState::Wall;
      c.attachStep[i] = when;
      c.vx[i] = 0.0;
      if (!slides_) c.vy[i] = 0.0;
    }
  }
  void captureAll(Colloids& c, std::int64_t when) const {
    for (std::size_t i = 0; i < c.size(); ++i) capture(c, i, when);
  }

  Motion motion(const Colloids& c, std::size_t i) const {
    if (c.state[i] == ColloidState::Free) return Motion::Free;
    return slides_ ? Motion::AlongWall : Motion::Fixed;
  }

 private:
  Channel channel_;
  bool binds_, slides_;
  double touch_;
};

}  // namespace clogsim
