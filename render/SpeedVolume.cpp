#include "SpeedVolume.h"

#include <stdexcept>

namespace clogsim::render {

void SpeedVolume::check() const {
  if (nx < 1 || ny < 1 || nz < 1 || !(cellSize > 0.0) ||
      values.size() !=
          static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz))
    throw std::invalid_argument("field of " + std::to_string(nx) + " x " + std::to_string(ny) + " x " +
                                std::to_string(nz) + " cells has " + std::to_string(values.size()) +
                                " values");
}

int SpeedVolume::layerIndex(int sliceZ) const {
  if (sliceZ >= 0 && nz == 1) throw std::invalid_argument("--slice-z needs a 3-D run (its fields are 2-D)");
  const int layer = sliceZ < 0 ? nz / 2 : sliceZ;
  if (layer >= nz)
    throw std::invalid_argument("--slice-z " + std::to_string(sliceZ) +
                                " is outside the slot's depth (cell layers 0 to " + std::to_string(nz - 1) +
                                ")");
  return layer;
}

FlowField SpeedVolume::layer(int sliceZ) const {
  check();
  const int k = layerIndex(sliceZ);
  FlowField f;
  f.nx = ny;
  f.ny = nx;
  f.cellSize = cellSize;
  f.quantity = quantity;
  f.unit = unit;
  f.values.resize(static_cast<std::size_t>(nx) * ny);
  for (int i = 0; i < ny; ++i)
    for (int j = 0; j < nx; ++j)
      f.values[static_cast<std::size_t>(i) + static_cast<std::size_t>(ny) * j] = at(j, i, k);
  return f;
}

}  // namespace clogsim::render
