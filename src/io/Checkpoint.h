#pragma once
// HDF5 checkpoints: everything a restart needs, so that N steps straight and
// N/2 + checkpoint + restart + N/2 give bitwise the same state.
//
// A checkpoint file is a 512-byte header of ours followed by an HDF5 file.
// The header is text padded with NULs:
//   clogsim checkpoint
//   format_version 3
//   xxh3_64 <16 hex digits>      the XXH3 checksum of every byte after the header
//   hdf5_bytes <N>               how many bytes follow the header
// A checkpoint's header, length and checksum are checked before HDF5 sees a
// byte of it (the checksum over the file read in blocks, never held whole),
// so a damaged or truncated file is refused with its name, and never reaches
// the HDF5 parser; HDF5 then reads the arrays from the file itself. HDF5 looks for its superblock at
// offsets 0, 512, 1024, ..., so h5dump and h5py open the file as it is (the
// header is what HDF5 calls a user block).
//
// HDF5 layout:
//   /                 attributes: format = "clogsim checkpoint", format_version,
//                     step (collision steps done), time (t0), program (version
//                     and revision), config (the resolved TOML of the run)
//   /solvent/x, y     positions, a0 (float64, in the current sorted order)
//   /solvent/vx, vy   velocities, a0/t0
//   /solvent/z, vz    3-D slot only (box.lz > 0): depth and its velocity
//   /colloids/x, y    centres, a0 (float64; empty arrays when colloids are off)
//   /colloids/vx, vy  velocities, a0/t0
//   /colloids/fx, fy  forces of the current positions, kT/a0
//   /colloids/mass    M, m;  /colloids/radius  sigma/2, a0
//   /colloids/state   uint8: 0 free, 1 immobilised by a sticky wall
//   /colloids/id      uint32: stable identity (insertion order)
//   /colloids/attach_step  int64: MD step at which it stuck; -1 = never
//   /colloids/z, vz, fz    3-D slot only (box.lz > 0): the spheres' depth, its
//                     velocity and force (the other sphere arrays as above)
//   /accumulators/*   partial sums of the output averages (float64 arrays)
// Version 2 (the same HDF5 layout without our header, so without a checksum)
// is still read, and said to be unverified; version 1 (solvent only) is
// refused with a message naming the versions this clogsim reads.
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
// documents and tests best. HDF5 builds and parses the file in memory (its
// core driver): the disk is written by one atomic write of ours, so a full
// disk is one clear error and leaves nothing of HDF5 half-open.
//
// Files are named checkpoint_<step>.h5 in <run>/checkpoints/, written to a
// temporary name, synced and renamed, so a kill at any moment leaves the
// previous checkpoint intact; the newest two are kept.
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sim/Checkpointer.h"
#include "sim/OutputHook.h"
#include "sim/State.h"
#include "colloids/Spheres.h"
#include "solvent/Srd3d.h"

namespace clogsim {

class DistributedSolvent;  // parallel/DistributedSolvent.h

struct CheckpointData {
  int formatVersion = 0;
  std::uint64_t step = 0;
  std::string program;     ///< "clogsim 0.1.0, revision ..." of the writer
  std::string configToml;  ///< the resolved config of the run
  SolventParticles solvent;
  std::vector<double> z, vz;  ///< 3-D slot only (box.lz > 0): /solvent/z, /solvent/vz; else empty
  Colloids colloids;  ///< empty when colloids are off
  std::vector<double> colloidZ, colloidVz, colloidFz;  ///< 3-D slot only: /colloids/z, vz, fz; else empty
  NamedArrays accumulators;
  bool verified = false;  ///< its checksum was checked (false: a version-2 file, which has none)
};

/// The spheres' x, y parts (and mass, radius, state, id, attach step) as
/// colloids, as /colloids stores them; and the spheres back from those and z, vz, fz.
Colloids planeColloids(const Spheres& s);
Spheres spheresOf(const Colloids& c, const std::vector<double>& z, const std::vector<double>& vz,
                  const std::vector<double>& fz);

class Checkpoint {
 public:
  static constexpr int kFormatVersion = 3;
  static constexpr std::size_t kHeaderBytes = 512;
  static constexpr int kKeep = 2;  ///< checkpoints kept in a run folder

  /// Writes `path` atomically (temporary name, fsync, rename). Throws IoError.
  static void write(const std::string& path, const State& s, const NamedArrays& accumulators);
  /// The same for a 3-D slot: /solvent/z and vz, and the spheres (empty
  /// when colloids are off) with /colloids/z, vz and fz.
  static void writeSlot(const std::string& path, const Config& config, std::uint64_t step,
                        const SolventParticles3& p, const Spheres& spheres, const NamedArrays& accumulators);
  /// Under MPI, with every rank (collective): one checkpoint of the whole run
  /// at `path`, in the layout above (the solvent in the order of its global
  /// ids, as one process stores it), so that a restart may use any number of
  /// ranks. Rank 0 writes the metadata, config, colloids and its
  /// `accumulators` (`s.solvent` is not read) with the solvent arrays
  /// reserved; each rank writes its `block` of ids (DistributedSolvent::
  /// idBlock) into /solvent through MPI-IO (parallel HDF5); rank 0 then seals
  /// the file (checksum, header, rename). The same state gives the same bytes
  /// on any number of ranks. Only in an MPI build.
  static void writeCollective(const std::string& path, const State& s, const SolventIdBlock& block,
                              const NamedArrays& accumulators, const Spheres* spheres = nullptr);
  /// writeCollective into the run folder's checkpoint of meta.step (the
  /// config, the step and the colloids of `meta`, or the 3-D `spheres`
  /// when given), then rank 0 prunes the older ones; returns its path. Collective.
  static std::string writeCollectiveIn(const std::string& runDir, const State& meta, const SolventIdBlock& block,
                                       const NamedArrays& accumulators, const Spheres* spheres = nullptr);
  /// Reads and checks a checkpoint (length, checksum, layout). Throws IoError naming the file and the problem.
  static CheckpointData read(const std::string& path);
  /// The header of a checkpoint whose HDF5 part is `hdf5Image`.
  static std::string header(std::string_view hdf5Image);

  /// <runDir>/checkpoints
  static std::string folder(const std::string& runDir);
  /// <runDir>/checkpoints/checkpoint_<step, 12 digits>.h5
  static std::string pathFor(const std::string& runDir, std::uint64_t step);
  /// The completed checkpoints of a run folder, oldest first.
  static std::vector<std::string> all(const std::string& runDir);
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

/// An MPI run's checkpoints: every rank calls write() at the same steps (rank
/// 0 through its run loop, the others through theirs), and they write one
/// file together (Checkpoint::writeCollective) from the ranks' own particles,
/// without gathering them; rank 0 keeps the newest kKeep.
class CollectiveCheckpointer : public Checkpointer {
 public:
  /// Rank 0 creates the folder (throws IoError if it cannot).
  CollectiveCheckpointer(std::string runDir, const DistributedSolvent& share);
  /// `s`: the step and config (its solvent and colloids are not read: they
  /// come from the share); `accumulators`: rank 0's, empty on the others.
  std::string write(const State& s, const NamedArrays& accumulators) override;

 private:
  std::string runDir_;
  const DistributedSolvent& share_;
};

}  // namespace clogsim
