#pragma once
// The .pvd index of one VTK time series (ParaView's "Collection" file): one
// <DataSet timestep="t" file="..."/> per written file, t the simulation time
// in t0. It is rewritten whole through writeFileAtomic after every new file,
// and a file is added only after it was renamed into place, so a kill at any
// moment leaves an index that lists complete files only.
//
// File names carry the step ("<stem>_<12-digit step>.<ext>"), which is how a
// restart rebuilds the index from the files on disk and drops the ones
// written after the checkpoint.
#include <cstdint>
#include <string>
#include <vector>

namespace clogsim {

class PvdIndex {
 public:
  /// path: the .pvd file; entries are file names relative to its folder.
  explicit PvdIndex(std::string path) : path_(std::move(path)) {}

  /// Restart: reads the existing index and keeps the entries of steps <= step.
  /// Nothing is written. No index yet means no entries; an unreadable one throws IoError.
  void loadUpTo(std::uint64_t step);
  /// Restart: the entries are the files <folder>/<stem>/<stem>_<step>.<ext>
  /// on disk with step <= `step` (time = step * dt), or their parallel form
  /// .p<ext> (an MPI run's, whose pieces <stem>_<step>_p<rank>.<ext> it
  /// names: a run continued on another number of ranks mixes the two),
  /// whatever the old index says (it may be missing, garbled or list files
  /// that are gone); files of later steps, written after the checkpoint,
  /// pieces included, are deleted. Returns how many
  /// entries differ from what the old index listed (0 when it was right), and
  /// rewrites the index when any do.
  int rebuildUpTo(std::uint64_t step, double dt, const std::string& stem, const std::string& ext);
  /// Adds an entry and rewrites the index atomically.
  void add(std::uint64_t step, double time, const std::string& relativeFile);

  struct Entry {
    std::uint64_t step;
    double time;       ///< t0
    std::string file;  ///< relative to the index's folder
  };
  const std::vector<Entry>& entries() const { return entries_; }
  const std::string& path() const { return path_; }

  /// "<stem>_<12-digit step>.<ext>"
  static std::string fileName(const std::string& stem, std::uint64_t step, const std::string& ext);

 private:
  void write() const;
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace clogsim
