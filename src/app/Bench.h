#pragma once
// `clogsim bench srd`: the speed and memory figures of the SRD solvent.
#include "sim/Config.h"

namespace clogsim {

struct BenchOptions {
  std::int64_t steps = 500;   ///< timed steps
  std::int64_t warmup = 50;   ///< untimed steps first (page faults, first sort)
};

/// Prints the benchmark lines to stdout; returns 0.
int benchSrd(const Config& config, const BenchOptions& options);

/// `clogsim bench colloids`: the SRD-MD system (colloids.area_fraction = 0.04
/// unless the config sets colloids); prints MD steps/s and particle-steps/s.
int benchColloids(Config config, const BenchOptions& options);

/// `clogsim measure vacf`: velocity autocorrelation of the colloids (one disc
/// unless the config sets colloids) and the diffusion coefficient
/// D = (1/2) integral <V(0).V(t)> dt (2-D), printed as a table.
int measureVacf(Config config, std::int64_t warmup, std::int64_t steps, std::int64_t lags);

/// `clogsim measure potential`: the colloid-colloid potential (and the coated
/// wall's mirror image) for eps_cc = 2, 5, 10, 20, 50 kT with the configured
/// shape, as CSV on stdout: the table behind media/potential.csv.
int measurePotential(const Config& config);

}  // namespace clogsim
