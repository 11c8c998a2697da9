#pragma once
// The run loop: builds the state from a validated config, advances it with
// the Integrator and calls the periodic output hooks (time series, velocity
// profile). Output hooks read the state and never change it.
//
// A run folder holds:
//   config.toml     the resolved input (every key), with the revision
//   timeseries.csv  one row every output.interval steps
//   profile.csv     v_y(x) averaged after run.warmup, with the fitted and the
//                   analytic Poiseuille parabola
//   summary.txt     fitted viscosity and slip against the analytic numbers
#include <memory>
#include <string>

#include "sim/Integrator.h"
#include "sim/Observables.h"
#include "sim/State.h"

namespace clogsim {

struct RunSummary {
  std::int64_t steps = 0;
  double seconds = 0.0;
  double particleStepsPerSecond = 0.0;
  ParabolaFit fit;
  double viscosityError = 0.0;  ///< standard error from time blocks, a0^2/t0
  double slipError = 0.0;       ///< standard error of the mean wall slip
  bool steady = false;          ///< warm-up of at least 3 slowest-mode lifetimes: the fit means something
  double analyticViscosity = 0.0;  ///< kinematic, a0^2/t0
  double meanTemperature = 0.0;    ///< over the time-series rows after warm-up
};

class Simulation {
 public:
  explicit Simulation(const Config& config);

  State& state() { return state_; }
  const State& state() const { return state_; }

  /// The colloid MD of the integrator (null without colloids).
  const ColloidDynamics* integratorColloids() const { return integrator_.colloidDynamics(); }

  /// Steps the state without any output (tests, benchmarks).
  void advance(std::int64_t steps);

  /// The full run of config.run.steps with every output into `outputDir`,
  /// which must have been prepared (prepareOutputDirectory).
  RunSummary run(const std::string& outputDir, bool progress);

 private:
  State state_;
  Integrator integrator_;
};

/// Analytic Poiseuille profile of a 2-D slit of width lx: v(x) = g x (lx - x) / (2 nu).
double poiseuilleVelocity(double x, double lx, double g, double nu);

}  // namespace clogsim
