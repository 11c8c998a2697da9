#pragma once
// HDF5 checkpoints: everything a restart needs, so that N steps straight and
// N/2 + checkpoint + restart + N/2 give bitwise the same state.
//
// File layout (format_version 2):
//   /                 attributes: format = "clogsim checkpoint", format_version,
//                     step (collision steps done), time (t0), program (version
//                     and revision), config (the resolved TOML of the run)
//   /solvent/x, y     positions, a0 (float64, in the current sorted order)
//   /solvent/vx, vy   velocities, a0/t0
//   /colloids/x, y    centres, a0 (float64; empty arrays when colloids are off)
//   /colloids/vx, vy  velocities, a0/t0
//   /colloids/fx, fy  forces of the current positions, kT/a0
//   /colloids/mass    M, m;  /colloids/radius  sigma/2, a0
//   /colloids/state   uint8: 0 free, 1 immobilised by a sticky wall
//   /colloids/id      uint32: stable identity (insertion order)
//   /colloids/attach_step  int64: MD step at which it stuck; -1 = never
//   /accumulators/*   partial sums of the output averages (float64 arrays)
// Version 1 (solvent only) is refused with a message naming both versions.
//
// Not stored, because it is rebuilt from the stored state at the start of
// every collision interval, identically in a straight and a restarted run:
// the cell scratch array (every step); the colloid MD's reach lists, near
// solvent set, skin margin and start positions (ColloidDynamics::
// beginInterval, from the colloid positions and velocities); the colloid
// cell list and the forces (recomputed from the positions at the start of
// ColloidDynamics::integrate, so the stored fx, fy are for output only); the
// MD step counter (step * colloids.md_steps). The sort schedule is keyed by
// the step. Random numbers are keyed by step, so no generator state exists
// to store. The MD's diagnostic counters (margin violations, mean near
// count; bench only) restart from zero.
//
// The C API of HDF5 (not the C++ one): it reports errors by return value,
// which we turn into one-line messages, with the library's own error stack
// printing switched off; and it is the API Debian's libhdf5-dev serial build
// documents and tests best.
//
// Files are named checkpoint_<step>.h5 in <run>/checkpoints/, written to a
// temporary name, synced and renamed, so a kill at any moment leaves the
// previous checkpoint intact; the newest two are kept.
#include <cstdint>
#include <string>
#include <vector>

#include "sim/Checkpointer.h"
#include "sim/OutputHook.h"
#include "sim/State.h"

namespace clogsim {

struct CheckpointData {
  int formatVersion = 0;
  std::uint64_t step = 0;
  std::string program;     ///< "clogsim 0.1.0, revision ..." of the writer
  std::string configToml;  ///< the resolved config of the run
  SolventParticles solvent;
  Colloids colloids;  ///< empty when colloids are off
  NamedArrays accumulators;
};

class Checkpoint {
 public:
  static constexpr int kFormatVersion = 2;
  static constexpr int kKeep = 2;  ///< checkpoints kept in a run folder

  /// Writes `path` atomically (temporary name, fsync, rename). Throws IoError.
  static void write(const std::string& path, const State& s, const NamedArrays& accumulators);
  /// Reads and checks a checkpoint. Throws IoError naming the file and the problem.
  static CheckpointData read(const std::string& path);

  /// <runDir>/checkpoints
  static std::string folder(const std::string& runDir);
  /// <runDir>/checkpoints/checkpoint_<step, 12 digits>.h5
  static std::string pathFor(const std::string& runDir, std::uint64_t step);
  /// The newest checkpoint of a run folder; `arg` may also name a .h5 file. Throws IoError if none.
  static std::string find(const std::string& arg);
  /// Deletes all but the newest kKeep checkpoints and stale temporary files.
  static void prune(const std::string& runDir);
};

/// The run loop's checkpoints as HDF5 files in <runDir>/checkpoints/, the
/// newest kKeep kept.
class HdfCheckpointer : public Checkpointer {
 public:
  /// Creates the folder (throws IoError if it cannot).
  explicit HdfCheckpointer(std::string runDir);
  std::string write(const State& s, const NamedArrays& accumulators) override;

 private:
  std::string runDir_;
};

}  // namespace clogsim
