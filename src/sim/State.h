#pragma once
// Everything a run is made of at one instant: what a restart needs.
#include <cstdint>
#include <memory>

#include "colloids/Colloids.h"
#include "sim/Config.h"
#include "sim/SolventSums.h"
#include "solvent/SolventParticles.h"

namespace clogsim {

struct State {
  Config config;             ///< the validated input
  SolventParticles solvent;  ///< SRD particles
  Colloids colloids;         ///< MD discs (empty when colloids are off)
  std::uint64_t step = 0;    ///< collision steps done
  /// An MPI run's rank 0 only (null elsewhere, and not part of a
  /// checkpoint): the solvent's moments at this step, reduced over the
  /// ranks, which the outputs read; `solvent` then holds every particle
  /// only on the steps the in-run frames and Catalyst read them
  /// (SolventSample::particlesGathered).
  std::shared_ptr<const SolventSample> sample;
  double time() const { return static_cast<double>(step) * config.solvent.dt; }  ///< t0
};

/// Builds the initial state of a validated config: particles uniform in the
/// box, velocities as config.solvent.initialVelocities says, total momentum
/// zero. Each particle's draws are keyed by its index. With colloids, the
/// discs are inserted (ColloidInsertion) and solvent particles inside their
/// repulsive shells drawn again; throws ConfigError if the discs do not fit.
State makeInitialState(const Config& config);

}  // namespace clogsim
