#pragma once
// The solvent-field series for ParaView: <run>/fields.pvd indexing
// <run>/fields/fields_<step>.vti, one file every output.vtk_interval steps.
//
// Each .vti is 2-D image data of Lx x Ly unit cells (points at integer
// coordinates, z = 0), so the bounds are the box. Arrays are CELL data, one
// value per SRD cell of the unshifted grid, averaged over the samples taken
// every output.field_sample_interval steps since the previous file (FieldAverager):
//   velocity     3 components (u_x, u_y, 0), a0/t0  (z = 0 so Glyph works)
//   speed        |u|, a0/t0
//   density      particles per a0^2
//   temperature  kT
//   vorticity    du_y/dx - du_x/dy, 1/t0
// Field data: TimeValue (t0, ParaView's time of a plain file series), Step,
// PhysicalTime (s, t * output.seconds_per_time; NaN until that is
// calibrated), Samples, and the strings Program (version and revision),
// Config (the resolved TOML) and Units.
// Arrays are float32 (they are averages for viewing; the checkpoint keeps the
// exact state), in VTK's binary appended format with zlib compression.
// Each file is written to a temporary name and renamed before the .pvd lists it.
//
// An MPI run of two or more ranks writes the series in pieces: every rank
// averages the cells of its slab's rows (from the exact moments its ranks
// reduced, State::sample) and writes them as fields_<step>_p<rank>.vti (the
// image data of its rows' extent, with the same arrays and field data), and
// rank 0 writes fields_<step>.pvti, which ParaView reads as the whole grid,
// and lists it in fields.pvd. This hook then runs on every rank, at the same
// steps; its partial sums go to a checkpoint gathered on rank 0 in the
// one-process layout (and come back scattered), so that a run may restart on
// any number of ranks.
//
// The colloid (.vtu) and deposit-map series follow the same pattern, with
// the same field data and writer settings: VtkSeries.h.
#include <vtkSmartPointer.h>

#include <memory>
#include <string>

#include "parallel/SlabDecomposition.h"
#include "sim/FieldAverager.h"
#include "sim/OutputHook.h"
#include "vtkio/VtkSeries.h"

class vtkImageData;

namespace clogsim {

class VtkFieldWriter : public OutputHook {
 public:
  /// `pieces`: this process is one of an MPI run's ranks (two or more), and
  /// writes its slab's piece.
  explicit VtkFieldWriter(const Config& config, bool pieces = false);
  void begin(const State& s, const std::string& dir, bool restarted) override;
  void afterStep(const State& s) override;
  /// Collective with pieces: rank 0's `out` receives the whole grid's sums.
  void save(NamedArrays& out) const override;
  /// Collective with pieces: rank 0's `in` is scattered over the ranks.
  void restore(const NamedArrays& in) override;
  std::uint64_t bytesWritten() const override { return series_.bytesWritten(); }
  std::string name() const override { return "fields"; }

  /// Writes the current average of `s` as one .vti at `path` (atomic).
  void writeFile(const State& s, const std::string& path) const;

 private:
  vtkSmartPointer<vtkImageData> image(const State& s, const CellFields& f) const;
  /// Every rank's piece, then rank 0's .pvti (collective).
  void writePieces(const State& s);
  Config config_;
  bool pieces_;
  int rank_ = 0;
  SlabDecomposition slabs_;  ///< the MPI ranks' rows (one slab of every row on one process)
  FieldAverager averager_;
  VtkSeries series_;
  std::string dir_;
};

}  // namespace clogsim
