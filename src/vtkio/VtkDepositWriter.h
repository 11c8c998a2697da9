#pragma once
// The deposit-map series for ParaView: <run>/deposits.pvd indexing
// <run>/deposits/deposits_<step>.vti, one file every output.vtk_interval
// steps (added only when colloids are on).
//
// Each .vti is 2-D image data of Lx x Ly cells of 1 a0 (bounds = the box,
// like the fields series). CELL data (instantaneous, float32), from
// DepositMap (8 x 8 sub-points per cell):
//   occupancy          area fraction of the cell covered by deposited discs
//                      (on a wall or in a cluster connected to one), 0..1
//   colloid_occupancy  area fraction covered by any disc, 0..1
// Field data as every series (VtkSeries.h): TimeValue, Step, PhysicalTime,
// Program, Config, Units. The wall coverage along y stays in coverage.csv.
#include "deposits/DepositAnalysis.h"
#include "deposits/DepositMap.h"
#include "sim/OutputHook.h"
#include "vtkio/VtkSeries.h"

namespace clogsim {

class VtkDepositWriter : public OutputHook {
 public:
  explicit VtkDepositWriter(const Config& config);
  void begin(const State& s, const std::string& dir, bool restarted) override;
  void afterStep(const State& s) override;
  std::uint64_t bytesWritten() const override { return series_.bytesWritten(); }
  std::string name() const override { return "deposits"; }

  /// Writes the deposit map of `s` as one .vti at `path` (atomic).
  void writeFile(const State& s, const std::string& path) const;

 private:
  std::int64_t interval_;
  double secondsPerTime_;
  DepositAnalysis analysis_;
  DepositMap map_;
  VtkSeries series_{"deposits", "vti"};
};

}  // namespace clogsim
