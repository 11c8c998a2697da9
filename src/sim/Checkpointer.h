#pragma once
// Where the run loop puts its checkpoints: every output.checkpoint_interval
// steps, at the end, and on SIGINT/SIGTERM. The loop only decides when; the
// format (HDF5, io/Checkpoint.h) is the implementer's.
#include <string>

#include "sim/OutputHook.h"

namespace clogsim {

class Checkpointer {
 public:
  virtual ~Checkpointer() = default;
  /// Writes the state and the hooks' partial sums; returns the file written.
  virtual std::string write(const State& s, const NamedArrays& accumulators) = 0;
  /// Bytes written so far.
  virtual std::uint64_t bytesWritten() const { return 0; }
};

}  // namespace clogsim
