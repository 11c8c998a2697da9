#include "sim/Config.h"

#include <cmath>
#include <stdexcept>

#include "core/Errors.h"

namespace clogsim {

DrivingReport driving(const Config& c) {
  DrivingInputs in;
  in.statedBodyForce = c.flow.bodyForce;
  in.meanVelocity = c.flow.meanVelocity;
  in.peclet = c.flow.peclet;
  in.colloidDiffusion = c.flow.colloidDiffusion;
  in.colloidRadius = 0.5 * c.colloids.diameter;
  try {
    return resolveDriving(c.solvent, in, Channel(c.box));
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
}

double bodyForce(const Config& c) { return driving(c).bodyForce; }

std::size_t solventParticleCount(const Config& c) {
  return static_cast<std::size_t>(std::llround(c.solvent.density * c.box.cells()));
}

std::size_t colloidCount(const Config& c) {
  return c.colloids.enabled() ? discCount(c.colloids, c.box.area()) : 0;
}

}  // namespace clogsim
