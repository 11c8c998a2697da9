#pragma once
// Everything a run is made of at one instant: what a restart needs.
#include <cstdint>

#include "io/Config.h"
#include "solvent/SolventParticles.h"

namespace clogsim {

struct State {
  Config config;             ///< the validated input
  SolventParticles solvent;  ///< SRD particles
  std::uint64_t step = 0;    ///< collision steps done
  double time() const { return static_cast<double>(step) * config.solvent.dt; }  ///< t0
};

/// Builds the initial state of a validated config: particles uniform in the
/// box, velocities as config.solvent.initialVelocities says, total momentum
/// zero. Each particle's draws are keyed by its index.
State makeInitialState(const Config& config);

}  // namespace clogsim
