#pragma once
// Continuing a run from a checkpoint. Everything is read and checked before
// anything in the run folder changes: the checkpoint itself (io/Checkpoint.h),
// its config, and the command line on top of it, which may change only the
// keys the registry marks as such (how long, how fast, how chatty, how often
// to checkpoint, which frames to draw: io/ConfigKeys.h); anything else would
// make the continuation a different run.
#include <functional>
#include <string>
#include <vector>

#include "sim/OutputHook.h"
#include "sim/State.h"

namespace clogsim {

struct Restart {
  std::string checkpoint;  ///< the file read
  std::string runDir;      ///< the folder the run continues in
  Config config;           ///< the validated config of the continuation
  State state;             ///< the state at the checkpoint
  std::vector<double> z, vz;  ///< 3-D slot only: the solvent's depth and its velocity
  std::vector<double> colloidZ, colloidVz, colloidFz;  ///< 3-D slot only: the spheres' depth, velocity and force
  NamedArrays accumulators;  ///< the outputs' partial sums
  std::vector<std::string> refused;  ///< newer checkpoints of the run that failed a check
};

/// `arg`: a run folder (its newest checkpoint that passes every check, with a
/// warning naming each newer one refused) or a checkpoint file (that one);
/// `commandLine` applies the command line's files and settings to a config.
/// A checkpoint passes if its checksum and layout are right (io/Checkpoint.h),
/// its stored config is valid, and its state fits that config: particle and
/// disc counts, every position inside the box, finite velocities and forces,
/// the discs' radius and mass, their ids, their sticking steps.
/// Throws IoError (no usable checkpoint) or ConfigError (the command line).
Restart openRestart(const std::string& arg, const std::function<void(Config&)>& commandLine);

/// Once the continuation is set up: renames refused checkpoints to
/// "<name>.refused" (kept for inspection, no longer picked up) and removes
/// the temporary files a killed run left in the folder and its subfolders.
void tidyRunFolder(const Restart& r);

}  // namespace clogsim
