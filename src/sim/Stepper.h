#pragma once
// What advances a run's state by one collision interval, as the run loop
// (Simulation) sees it: the Integrator on one process by default, or an MPI
// rank's share of the solvent (parallel/DistributedSolvent.h), which hands
// the loop the whole state on the steps an output reads it.
#include "sim/State.h"

namespace clogsim {

class Stepper {
 public:
  virtual ~Stepper() = default;
  /// Advances `s` by one step (s.step + 1).
  virtual void step(State& s) = 0;
  /// The signal on which every process of the run agrees to stop now, else 0.
  virtual int stopSignal() = 0;
};

}  // namespace clogsim
