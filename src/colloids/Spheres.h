#pragma once
// The colloids of the 3-D slot: spheres of diameter sigma and mass M, as a
// structure of arrays (the 3-D counterpart of Colloids.h). `state` says
// whether a sphere moves freely or was bound by a sticky wall (since
// attachStep, an MD step). A bound sphere is immobilised: the only reading
// of the sticky wall that 3-D runs have so far.
#include <cstdint>
#include <vector>

#include "colloids/Colloids.h"

namespace clogsim {

struct Spheres {
  std::vector<double> x, y, z;     ///< centre, a0
  std::vector<double> vx, vy, vz;  ///< velocity, a0/t0
  std::vector<double> fx, fy, fz;  ///< total force at the end of the last interval, kT/a0
  std::vector<double> mass;        ///< M, m
  std::vector<double> radius;      ///< sigma/2, a0
  std::vector<ColloidState> state;
  std::vector<std::uint32_t> id;         ///< stable identity (insertion order)
  std::vector<std::int64_t> attachStep;  ///< MD step at which it stuck to a wall; -1 = never

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    for (auto* a : {&x, &y, &z, &vx, &vy, &vz, &fx, &fy, &fz, &mass, &radius}) a->resize(n, 0.0);
    state.resize(n, ColloidState::Free);
    id.resize(n, 0);
    attachStep.resize(n, -1);
  }
  /// Appends a free sphere at rest.
  void add(double px, double py, double pz, double m, double r) {
    const std::size_t i = size();
    resize(i + 1);
    x[i] = px;
    y[i] = py;
    z[i] = pz;
    mass[i] = m;
    radius[i] = r;
    id[i] = static_cast<std::uint32_t>(i);
  }
};

}  // namespace clogsim
