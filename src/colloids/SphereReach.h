#pragma once
// For every fixed unit cell of the slot, the spheres whose ball of a given
// radius R overlaps the cell (entries in sphere order): a point meets every
// sphere within R of it by visiting its own cell's list. The 3-D counterpart
// of ReachList.h, rebuilt at the start of every collision interval with
// R = r_cs + margin + skin (SphereDynamics.h says why).
#include <cstdint>
#include <vector>

#include "colloids/Spheres.h"
#include "geometry/Slot.h"

namespace clogsim {

class SphereReach {
 public:
  explicit SphereReach(const Slot& slot) : slot_(slot), start_(slot.fixedCellCount() + 1, 0) {}

  /// Lists every sphere of `s` in the cells its ball of `radius` overlaps.
  void build(const Spheres& s, double radius);
  std::size_t cellOf(double x, double y, double z) const { return slot_.fixedCellOf(x, y, z); }
  /// Per fixed cell, a lower bound of the distance from any point of the
  /// cell to the centre of a sphere listed there (rounded down to float;
  /// +inf where none is listed), as ReachList::nearestDistance.
  const float* nearestDistance() const { return nearest_.data(); }
  /// f(i, dx, dy, dz, r2) for every sphere i listed in the cell of (x, y, z),
  /// (dx, dy, dz) the separation from sphere i to the point.
  template <class F>
  void forEach(const Spheres& s, double x, double y, double z, F&& f) const {
    const std::size_t k = slot_.fixedCellOf(x, y, z);
    for (std::uint32_t e = start_[k]; e < start_[k + 1]; ++e) {
      const std::uint32_t i = entries_[e];
      double dx, dy, dz;
      slot_.separation(x, y, z, s.x[i], s.y[i], s.z[i], dx, dy, dz);
      f(i, dx, dy, dz, dx * dx + dy * dy + dz * dz);
    }
  }

 private:
  template <class F>
  void forCells(const Spheres& s, std::size_t i, double R, F&& f) const;
  Slot slot_;
  std::vector<std::uint32_t> start_, entries_, fill_, seen_;
  std::vector<float> nearest_;
};

}  // namespace clogsim
