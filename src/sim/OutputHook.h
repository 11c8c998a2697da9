#pragma once
// A periodic output of the run loop: the time series, the velocity profile,
// the VTK series of fields, discs and deposits, in-run frames. Hooks read
// the state and never change it. A hook that accumulates between outputs (a
// time average) hands its partial sums to the checkpoint, so that a restarted
// run writes the same files as a straight one.
#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "sim/State.h"

namespace clogsim {

/// Named arrays of partial sums, stored in a checkpoint under /accumulators.
using NamedArrays = std::map<std::string, std::vector<double>>;

class OutputHook {
 public:
  virtual ~OutputHook() = default;
  virtual std::string name() const = 0;
  /// Called once before the first step. `restarted`: `dir` holds the output of
  /// the run up to s.step, which the hook continues (and trims anything later).
  virtual void begin(const State& s, const std::string& dir, bool restarted) = 0;
  /// Called after every step.
  virtual void afterStep(const State& s) = 0;
  /// Called once after the last step of a run that reached its end (not
  /// after a stop by a signal): final files.
  virtual void finish(const State& /*s*/) {}
  /// Partial sums a restart needs; names must be unique across hooks (prefix them).
  virtual void save(NamedArrays& /*out*/) const {}
  virtual void restore(const NamedArrays& /*in*/) {}
  /// Why the run should stop now, before run.steps ("" to go on).
  virtual std::string stopReason() const { return ""; }
  /// Lines for summary.txt, each ending in a newline.
  virtual void summarize(std::ostream& /*out*/) const {}
  /// Bytes written so far (for the output-cost report).
  virtual std::uint64_t bytesWritten() const { return 0; }
};

}  // namespace clogsim
