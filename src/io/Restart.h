#pragma once
// Continuing a run from a checkpoint. Everything is read and checked before
// anything in the run folder changes: the checkpoint itself (io/Checkpoint.h),
// its config, and the command line on top of it, which may change only the
// keys the registry marks as such (how long, how fast, how chatty, how often
// to checkpoint, which frames to draw: io/ConfigKeys.h); anything else would
// make the continuation a different run.
#include <functional>
#include <string>

#include "sim/OutputHook.h"
#include "sim/State.h"

namespace clogsim {

struct Restart {
  std::string checkpoint;  ///< the file read
  std::string runDir;      ///< the folder the run continues in
  Config config;           ///< the validated config of the continuation
  State state;             ///< the state at the checkpoint
  NamedArrays accumulators;  ///< the outputs' partial sums
};

/// `arg`: a run folder (its newest checkpoint) or a checkpoint file;
/// `commandLine` applies the command line's files and settings to a config.
/// Throws IoError (the checkpoint) or ConfigError (the command line).
Restart openRestart(const std::string& arg, const std::function<void(Config&)>& commandLine);

}  // namespace clogsim
