#pragma once
// Everything a run is made of at one instant: what a restart needs.
#include <cstdint>

#include "colloids/Colloids.h"
#include "sim/Config.h"
#include "solvent/SolventParticles.h"

namespace clogsim {

struct State {
  Config config;             ///< the validated input
  SolventParticles solvent;  ///< SRD particles
  Colloids colloids;         ///< MD discs (empty when colloids are off)
  std::uint64_t step = 0;    ///< collision steps done
  double time() const { return static_cast<double>(step) * config.solvent.dt; }  ///< t0
};

/// Builds the initial state of a validated config: particles uniform in the
/// box, velocities as config.solvent.initialVelocities says, total momentum
/// zero. Each particle's draws are keyed by its index. With colloids, the
/// discs are inserted (ColloidInsertion) and solvent particles inside their
/// repulsive shells drawn again; throws ConfigError if the discs do not fit.
State makeInitialState(const Config& config);

}  // namespace clogsim
