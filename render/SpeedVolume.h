#pragma once
// A cell quantity of a 3-D slot as plain numbers (the speed of a fields_<step>.vti,
// or a test's hand-made field), and the layer of it the flow view draws.
#include <string>
#include <vector>

#include "FlowView.h"

namespace clogsim::render {

/// values[ix + nx * (iy + ny * iz)] (the .vti's cell order): x across (walls
/// at 0 and nx), y along the flow, z through the depth. A 2-D run's field is
/// one layer (nz = 1).
struct SpeedVolume {
  int nx = 0, ny = 0, nz = 0;
  double cellSize = 1.0;  ///< a0 per cell
  std::vector<double> values;
  std::string quantity = "speed";
  std::string unit = "a0/t0";

  double at(int ix, int iy, int iz) const {
    return values[static_cast<std::size_t>(ix) +
                  static_cast<std::size_t>(nx) *
                      (static_cast<std::size_t>(iy) + static_cast<std::size_t>(ny) * iz)];
  }
  /// Throws std::invalid_argument unless nx, ny, nz >= 1, cellSize > 0 and values has nx * ny * nz entries.
  void check() const;
  /// The layer index sliceZ means: itself, or the mid-depth layer nz / 2 for -1.
  /// Throws std::invalid_argument (naming --slice-z) for a 2-D field (nz = 1)
  /// given sliceZ >= 0, and for a layer outside the depth.
  int layerIndex(int sliceZ) const;
  /// That layer as the flow view's FlowField (its axes: x along, y across).
  FlowField layer(int sliceZ) const;
};

}  // namespace clogsim::render
