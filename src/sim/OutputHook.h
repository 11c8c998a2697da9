#pragma once
// A periodic output of the run loop (the VTK series of the solvent fields,
// the colloids and the deposit map). Hooks read the state and never change
// it. A hook that accumulates between outputs (a time average) hands its
// partial sums to the checkpoint, so that a restarted run writes the same
// files as a straight one.
#include <map>
#include <string>
#include <vector>

#include "sim/State.h"

namespace clogsim {

/// Named arrays of partial sums, stored in a checkpoint under /accumulators.
using NamedArrays = std::map<std::string, std::vector<double>>;

class OutputHook {
 public:
  virtual ~OutputHook() = default;
  /// Called once before the first step. `restarted`: `dir` holds the output of
  /// the run up to s.step, which the hook continues (and trims anything later).
  virtual void begin(const State& s, const std::string& dir, bool restarted) = 0;
  /// Called after every step.
  virtual void afterStep(const State& s) = 0;
  /// Partial sums a restart needs; names must be unique across hooks (prefix them).
  virtual void save(NamedArrays& /*out*/) const {}
  virtual void restore(const NamedArrays& /*in*/) {}
  /// Bytes written so far (for the output-cost report).
  virtual std::uint64_t bytesWritten() const { return 0; }
  virtual std::string name() const = 0;
};

}  // namespace clogsim
