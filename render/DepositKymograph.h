#pragma once
// The deposit kymograph: the wall coverage against time. For each wall, the
// fraction of every segment along the capillary covered by deposited discs
// (horizontal, flow to the right) against time (vertical, upwards), as a
// colour map with one colour legend; wall 0 (x = 0) on the left, wall 1
// (x = Lx) on the right. Where deposits start, grow and are scoured away
// reads at a glance.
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
  /// wall[w][k][s]: coverage of segment s of wall w at times[k], 0-1.
  std::vector<std::vector<double>> wall[2];

  int segments() const { return wall[0].empty() ? 0 : static_cast<int>(wall[0].front().size()); }
  /// Throws std::invalid_argument unless both walls have one row per time, all of the same segment count.
  void check() const;
};

/// Draws the map into a new window on `context` and reads it back (RGB).
/// The colour range is 0 to the largest coverage (at least 0.05), rounded up.
vtkSmartPointer<vtkImageData> renderDepositKymograph(OffscreenContext& context, const CoverageHistory& history,
                                               const std::string& title = "wall coverage by deposits");

}  // namespace clogsim::render
