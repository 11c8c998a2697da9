#pragma once
// The colloid series for ParaView: <run>/colloids.pvd indexing
// <run>/colloids/colloids_<step>.vtu, one file every output.vtk_interval
// steps (added only when colloids are on).
//
// Each .vtu is an unstructured grid with one point per disc (its centre,
// z = 0, float64) and one VTK_VERTEX cell per point, in the order of the
// colloid arrays. POINT data (instantaneous, not averaged):
//   radius       sigma/2, a0 (float32; Glyph with "Scale by" radius)
//   velocity     3 components (V_x, V_y, 0), a0/t0 (float32)
//   force        3 components (F_x, F_y, 0), kT/a0 (float32)
//   state        int: 0 free, 1 on a wall, 2 in a deposit connected to a wall
//                (DepositAnalysis)
//   cluster_id   int: id of the cluster's first disc (bond graph of DepositAnalysis)
//   attach_time  t0 at which the disc stuck to a sticky wall; -1 never (float64)
//   id           int: stable identity (insertion order)
// Field data as every series (VtkSeries.h): TimeValue, Step, PhysicalTime,
// Program, Config, Units. Binary appended, zlib, temporary name and rename.
#include "deposits/DepositAnalysis.h"
#include "sim/OutputHook.h"
#include "vtkio/VtkSeries.h"

namespace clogsim {

class VtkColloidWriter : public OutputHook {
 public:
  explicit VtkColloidWriter(const Config& config);
  void begin(const State& s, const std::string& dir, bool restarted) override;
  void afterStep(const State& s) override;
  std::uint64_t bytesWritten() const override { return series_.bytesWritten(); }
  std::string name() const override { return "colloids"; }

  /// Writes the colloids of `s` as one .vtu at `path` (atomic).
  void writeFile(const State& s, const std::string& path) const;

 private:
  std::int64_t interval_;
  double secondsPerTime_;
  double dtMd_;  ///< t0 per MD step
  DepositAnalysis analysis_;
  VtkSeries series_{"colloids", "vtu"};
};

}  // namespace clogsim
