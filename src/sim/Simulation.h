#pragma once
// The run loop: the state of a validated config (or of a checkpoint),
// advanced by the Integrator, with the periodic outputs as hooks. A run
// folder holds what its hooks write:
//   timeseries.csv  one row every output.interval steps (sim/TimeSeriesHook.h),
//                   and with colloids and walls coverage.csv
//   profile.csv     v_y(x) averaged after run.warmup, with the fitted and the
//                   analytic Poiseuille parabola (sim/ProfileHook.h)
//   summary.txt     the run's figures: speed, output cost, driving, k0, means,
//                   fitted viscosity and slip (written here, by a run that ends)
// plus what the caller adds: the config record and the checkpoints (io/), the
// VTK series (vtkio/), in-run frames (render/).
//
// A restarted run (built from a checkpoint's state and partial sums)
// continues in its folder: every hook continues its files and averages, and
// the state evolves exactly as it would have without the stop.
#include <memory>
#include <string>
#include <vector>

#include "sim/Checkpointer.h"
#include "sim/Integrator.h"
#include "sim/OutputHook.h"
#include "sim/ProfileHook.h"
#include "sim/State.h"
#include "sim/Stepper.h"
#include "sim/TimeSeriesHook.h"

namespace clogsim {

struct RunSummary {
  std::int64_t steps = 0;
  double seconds = 0.0;
  double particleStepsPerSecond = 0.0;
  ProfileResult profile;        ///< the velocity profile's fit (clean channels)
  double meanTemperature = 0.0; ///< over the time-series rows after warm-up, kT
  int stoppedBySignal = 0;      ///< SIGINT/SIGTERM number if the run stopped early, else 0
  std::string settled;          ///< why the run stopped before run.steps (a hook asked), else ""
  std::string lastCheckpoint;   ///< path of the checkpoint written last
  double outputSeconds = 0.0;   ///< wall time spent in output (hooks and checkpoints), s
  double hookSeconds = 0.0;        ///< of which output hooks, s
  double checkpointSeconds = 0.0;  ///< of which checkpoints, s
};

class Simulation {
 public:
  explicit Simulation(const Config& config);
  /// Continues a run from its state at a checkpoint and the partial sums of
  /// its outputs; `config` is the validated config of the continuation.
  Simulation(const Config& config, State restored, NamedArrays accumulators);
  /// A new run from `initial` (step 0), whose solvent may be elsewhere: a
  /// new MPI run's rank 0 holds the discs only, its ranks the particles.
  struct NewRunFrom {};
  Simulation(const Config& config, State initial, NewRunFrom);

  /// Adds a periodic output (after the run's own time series and profile).
  void addHook(std::unique_ptr<OutputHook> hook);
  /// Where the run puts its checkpoints (none without one: tests, benchmarks).
  void setCheckpointer(std::unique_ptr<Checkpointer> checkpointer);
  /// Whether the loop writes a periodic checkpoint after `step` (the last
  /// step's is written after the loop, with those on a stop): the schedule the
  /// other ranks of an MPI run follow too.
  static bool periodicCheckpointDue(const Config& config, std::uint64_t step);
  /// What steps the state in run() (default: the Integrator, here). An MPI
  /// run's rank 0 sets its share of the decomposed solvent; the Integrator
  /// (and its whole grid of cell sums) is then let go.
  void setStepper(std::unique_ptr<Stepper> stepper);
  Stepper& stepper() {
    if (stepper_) return *stepper_;
    return *integrator_;
  }
  const Stepper& stepper() const {
    if (stepper_) return *stepper_;
    return *integrator_;
  }

  State& state() { return state_; }
  const State& state() const { return state_; }
  /// The one-process integrator (not after setStepper).
  const Integrator& integrator() const { return *integrator_; }

  /// Steps the state without any output (tests, benchmarks).
  void advance(std::int64_t steps);

  /// The full run of config.run.steps with every output into `outputDir`,
  /// which must have been prepared (prepareOutputDirectory). `progress`:
  /// progress on stderr.
  RunSummary run(const std::string& outputDir, bool progress);

 private:
  void beginOutputs(const std::string& dir, bool progress);
  void afterStep(RunSummary& sum, std::vector<double>& hookSeconds);
  void checkpoint(RunSummary& sum);
  NamedArrays accumulators() const;
  void writeSummary(const std::string& dir, const RunSummary& sum, const std::vector<double>& hookSeconds) const;

  State state_;
  std::unique_ptr<Integrator> integrator_;
  bool restarted_ = false;
  NamedArrays restoredAccumulators_;
  TimeSeriesHook* series_ = nullptr;
  ProfileHook* profile_ = nullptr;
  std::vector<std::unique_ptr<OutputHook>> hooks_;
  std::unique_ptr<Checkpointer> checkpointer_;
  std::unique_ptr<Stepper> stepper_;
};

}  // namespace clogsim
