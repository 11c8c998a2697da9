#pragma once
// What advances a run's state by one collision interval, as the run loop
// (Simulation) sees it: the Integrator on one process by default, or an MPI
// rank's share of the solvent (parallel/DistributedSolvent.h), which hands
// the loop the whole state on the steps an output reads it.
#include <string>
#include <utility>
#include <vector>

#include "colloids/ColloidDynamics.h"
#include "sim/State.h"

namespace clogsim {

class Stepper {
 public:
  virtual ~Stepper() = default;
  /// Advances `s` by one step (s.step + 1).
  virtual void step(State& s) = 0;
  /// Whether the run stops after this step, agreed by every process of it
  /// (called once per step, after the outputs): the signal any process
  /// received (0: none), and whether the outputs of any settled (`settled`:
  /// this process's say so; run.stop_when_settled).
  struct StopVote {
    int signal = 0;
    bool settled = false;
  };
  virtual StopVote voteStop(bool settled) = 0;
  /// Wall time per phase of the step, in step order: (name, seconds).
  virtual std::vector<std::pair<std::string, double>> phaseSeconds() const = 0;
  /// The colloid MD (its counters for the summary), or null.
  virtual const ColloidDynamics* colloidDynamics() const = 0;
};

}  // namespace clogsim
