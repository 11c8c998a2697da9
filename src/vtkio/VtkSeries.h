#pragma once
// What the VTK series of a run share (VtkFieldWriter, VtkColloidWriter,
// VtkDepositWriter), so that they follow one convention:
//   * VtkSeries: <run>/<stem>.pvd indexing <run>/<stem>/<stem>_<step>.<ext>;
//     at a restart the index keeps the entries up to the checkpoint's step
//     (later files are overwritten as the run passes them again), and a file
//     is listed only after it was renamed into place;
//   * the field data every file carries: TimeValue (t0, ParaView's time of a
//     plain file series), Step, PhysicalTime (s, t * output.seconds_per_time;
//     NaN until that is calibrated), and the strings Program (version and
//     revision), Config (the resolved TOML) and Units;
//   * the writer settings: VTK's binary appended format (raw, not base64),
//     zlib level 1, 64-bit headers, written to a temporary name and renamed.
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/PvdIndex.h"
#include "sim/State.h"

class vtkDataObject;
class vtkFieldData;
class vtkImageData;
class vtkXMLWriter;

namespace clogsim {

namespace vtkseries {

void addFieldString(vtkFieldData* fd, const char* name, const std::string& value);
/// A float32 cell array of one or three components; a null component is written as zeros.
void addCellArray(vtkImageData* img, const char* name, const std::vector<const std::vector<double>*>& comps);
void addFieldDouble(vtkFieldData* fd, const char* name, double value);
/// TimeValue, Step and PhysicalTime of `s`.
void addTimeFieldData(vtkFieldData* fd, const State& s, double secondsPerTime);
/// Program, Config and Units.
void addProvenanceFieldData(vtkFieldData* fd, const State& s, const std::string& units);
/// Writes `data` with `w` (an XML writer of the matching type) to `path`
/// through a temporary name and a rename. Throws IoError.
void writeAtomic(vtkXMLWriter* w, vtkDataObject* data, const std::string& path);

/// An MPI run's image series in pieces: rank r's piece of
/// <stem>_<step>.pvti is <stem>_<step>_p<r>.vti, beside it.
std::string pieceName(const std::string& stem, std::uint64_t step, int rank);
/// Extents of image data in points: x0 x1 y0 y1 z0 z1.
using Extent = std::array<int, 6>;
/// The text of that .pvti: the whole extent (origin 0, spacing 1), its
/// float32 cell arrays (name, components; the first two are the active
/// scalars and vectors), and one piece per rank, in rank order.
std::string pvtiText(const Extent& whole, const std::vector<std::pair<std::string, int>>& cellArrays,
                     const std::vector<Extent>& pieces, const std::string& stem, std::uint64_t step);

}  // namespace vtkseries

class VtkSeries {
 public:
  /// stem "colloids", ext "vtu": colloids.pvd and colloids/colloids_<step>.vtu
  /// (ext "pvti": an MPI run's .pvti of pieces, VtkFieldWriter).
  VtkSeries(std::string stem, std::string ext) : stem_(std::move(stem)), ext_(std::move(ext)) {}
  /// Creates the folder; at a restart loads the index up to s.step (writes nothing).
  void begin(const State& s, const std::string& dir, bool restarted);
  /// The path of the file of step s.step.
  std::string pathFor(const State& s) const;
  /// Lists the file of s.step (already renamed into place) and counts its
  /// bytes, and `alsoBytes` (the pieces a .pvti file names).
  void added(const State& s, std::uint64_t alsoBytes = 0);
  std::uint64_t bytesWritten() const { return bytes_; }
  const std::string& stem() const { return stem_; }

 private:
  std::string relative(const State& s) const;
  std::string stem_, ext_, dir_;
  std::unique_ptr<PvdIndex> index_;
  std::uint64_t bytes_ = 0;
};

}  // namespace clogsim
