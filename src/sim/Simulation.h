#pragma once
// The run loop: builds the state from a validated config, advances it with
// the Integrator and calls the periodic output hooks (time series, velocity
// profile). Output hooks read the state and never change it.
//
// A run folder holds:
//   config.toml     the resolved input (every key), with the revision
//   timeseries.csv  one row every output.interval steps: time in t0 and in
//                   physical hours, flow, k/k0 against k0 of the clean channel
//                   (sim/CleanReference.h), deposits and detachments
//   profile.csv     v_y(x) averaged after run.warmup, with the fitted and the
//                   analytic Poiseuille parabola
//   summary.txt     the driving (g, v, Pe, Re, Ma), k0, mean k/k0, fitted
//                   viscosity and slip against the analytic numbers
//   checkpoints/    HDF5 checkpoints (io/Checkpoint.h): every
//                   output.checkpoint_interval steps, at the end, and on
//                   SIGINT/SIGTERM; the newest two are kept
//   coverage.csv    with colloids and walls: covered fraction of each wall segment
// plus whatever the output hooks write (VTK: fields/ and fields.pvd; with
// colloids colloids/, colloids.pvd, deposits/ and deposits.pvd).
//
// A restarted run (built from a checkpoint) continues in its folder: the time
// series (and coverage.csv) is trimmed to the checkpoint's step and appended to, the hooks
// continue their series and averages, and the state evolves exactly as it
// would have without the stop.
#include <memory>
#include <string>
#include <vector>

#include "io/Checkpoint.h"
#include "sim/OutputHook.h"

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
  // ---- restart and output cost (issue 6) ----
  int stoppedBySignal = 0;      ///< SIGINT/SIGTERM number if the run stopped early, else 0
  std::string settled;          ///< why the run stopped before run.steps (run.stop_when_settled), else ""
  std::string lastCheckpoint;   ///< path of the checkpoint written last
  double outputSeconds = 0.0;   ///< wall time spent in output (rows, hooks, checkpoints), s
  double hookSeconds = 0.0;        ///< of which output hooks (VTK series), s
  double checkpointSeconds = 0.0;  ///< of which checkpoints, s
};

class Simulation {
 public:
  explicit Simulation(const Config& config);
  /// Continues the run of a checkpoint. `config` is the validated config of
  /// the continuation; the caller has checked it agrees with the checkpoint's.
  Simulation(const Config& config, CheckpointData restored);

  /// Adds a periodic output, called after every step of run().
  void addHook(std::unique_ptr<OutputHook> hook);
  bool restarted() const { return restarted_; }

  State& state() { return state_; }
  const State& state() const { return state_; }

  const Integrator& integrator() const { return integrator_; }

  /// Steps the state without any output (tests, benchmarks).
  void advance(std::int64_t steps);

  /// The full run of config.run.steps with every output into `outputDir`,
  /// which must have been prepared (prepareOutputDirectory).
  RunSummary run(const std::string& outputDir, bool progress);

 private:
  State state_;
  Integrator integrator_;
  std::vector<std::unique_ptr<OutputHook>> hooks_;
  bool restarted_ = false;
  NamedArrays restoredAccumulators_;  ///< partial sums of the checkpoint, handed out in run()
};

/// Analytic Poiseuille profile of a 2-D slit of width lx: v(x) = g x (lx - x) / (2 nu).
double poiseuilleVelocity(double x, double lx, double g, double nu);

}  // namespace clogsim
