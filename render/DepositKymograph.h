#pragma once
// The deposit kymograph: the wall coverage against time. For each wall, the
// fraction of every segment along the capillary covered by deposited discs
// (horizontal, flow to the right) against time (vertical, upwards), as a
// colour map with one colour legend; wall 0 (x = 0) on the left, wall 1
// (x = Lx) on the right; a 3-D slot adds wall 2 (z = 0) and wall 3 (z = Lz)
// below them, in a 2 x 2 grid. Where deposits start, grow and are scoured
// away reads at a glance.
#include <vtkImageData.h>  // complete type: returned in a smart pointer
#include <vtkSmartPointer.h>

#include <string>
#include <vector>

namespace clogsim::render {

class OffscreenContext;

struct CoverageHistory {
  double length = 0.0;          ///< a0: the capillary length Ly the segments tile
  std::vector<double> times;    ///< one per row, increasing, in timeUnit
  std::string timeUnit = "t0";  ///< "h" when calibrated
  /// wall[w][k][s]: coverage of segment s of wall w at times[k], 0-1 (walls 2
  /// and 3, z = 0 and z = Lz, only in a 3-D slot; empty otherwise).
  std::vector<std::vector<double>> wall[4];

  int segments() const { return wall[0].empty() ? 0 : static_cast<int>(wall[0].front().size()); }
  /// 2, or 4 with the z walls.
  int walls() const { return wall[2].empty() && wall[3].empty() ? 2 : 4; }
  /// Throws std::invalid_argument unless every wall shown has one row per time, all of the same segment count.
  void check() const;
};

/// Draws the map into a new window on `context` and reads it back (RGB).
/// The colour range is 0 to the largest coverage (at least 0.05), rounded up.
vtkSmartPointer<vtkImageData> renderDepositKymograph(OffscreenContext& context, const CoverageHistory& history,
                                               const std::string& title = "wall coverage by deposits");

}  // namespace clogsim::render
