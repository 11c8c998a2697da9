#pragma once
// The MD colloids as a structure of arrays: discs of diameter sigma and mass
// M. `state` says whether a disc moves freely (Free) or was bound by a sticky
// wall (Wall, since attachStep): immobilised, or on the sliding reading of
// the sticky wall held at its distance from the wall and free along it.
#include <cstdint>
#include <vector>

namespace clogsim {

enum class ColloidState : std::uint8_t { Free = 0, Wall = 1 };

struct Colloids {
  std::vector<double> x, y;    ///< centre, a0
  std::vector<double> vx, vy;  ///< velocity, a0/t0
  std::vector<double> fx, fy;  ///< force of the current positions, kT/a0
  std::vector<double> mass;    ///< M, m
  std::vector<double> radius;  ///< sigma/2, a0
  std::vector<ColloidState> state;
  std::vector<std::uint32_t> id;         ///< stable identity (insertion order)
  std::vector<std::int64_t> attachStep;  ///< MD step at which it stuck to a wall; -1 = never

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n) {
    for (auto* a : {&x, &y, &vx, &vy, &fx, &fy, &mass, &radius}) a->resize(n, 0.0);
    state.resize(n, ColloidState::Free);
    id.resize(n, 0);
    attachStep.resize(n, -1);
  }
  /// Appends a free disc at rest.
  void add(double px, double py, double m, double r) {
    const std::size_t i = size();
    resize(i + 1);
    x[i] = px;
    y[i] = py;
    mass[i] = m;
    radius[i] = r;
    id[i] = static_cast<std::uint32_t>(i);
  }
};

}  // namespace clogsim
