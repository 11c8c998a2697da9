#pragma once
// k0 of k/k0: the mean solvent velocity of the clean channel at the
// same driving. Three sources (flow.k0):
//   analytic   the clean slit with the analytic SRD viscosity, g W^2 / (12 nu);
//              the measured SRD viscosity is about 2 % above the analytic
//              one at alpha = 90 deg, so k/k0 of a clean channel is ~0.98;
//   reference  a clean run first: the run's box, solvent and driving, no
//              colloids, its own seed (run.seed + 104729), started on the
//              analytic Poiseuille profile; 2 slowest-mode lifetimes
//              tau = W^2/(pi^2 nu) of relaxation, then the mean of <v_y>
//              sampled every 10 steps over flow.k0_steps (default 4 tau);
//   given      flow.k0_value (e.g. measured once per gradient by a study).
// The thermal noise of <v_y> is sqrt(kT/(m N)) and stays correlated for
// about tau, so the mean over T has the error sqrt(kT/(m N)) sqrt(2 tau / T),
// which is the `error` reported.
#include <cstdint>

#include "sim/Config.h"

namespace clogsim {

struct CleanFlow {
  double k0 = 0.0;     ///< clean-channel mean velocity, a0/t0
  double error = 0.0;  ///< its statistical error, a0/t0 (0 for analytic and given)
  std::int64_t steps = 0;  ///< steps run for it (0 unless measured)
  const char* source = "analytic";
};

/// Slowest flow mode lifetime of the channel, tau = W^2 / (pi^2 nu), in t0.
double slowestModeLifetime(const Config& c);

/// k0 as config.flow.k0 says; a reference run prints progress on stderr if `progress`.
CleanFlow cleanChannelFlow(const Config& config, bool progress);

}  // namespace clogsim
