#pragma once
// A tiny deterministic capillary for the view tests: 20 x 80 a0 (walls at
// x = 0 and x = 20, flow along y), a Poiseuille speed field on its cells,
// discs of radius 1.5 a0: a few free in the stream, a layer on each wall and
// a deposit grown from the lower wall, and a coverage history to match.
#include <cmath>

#include "DepositKymograph.h"
#include "DiscSet.h"
#include "FlowView.h"

namespace clogsim::test {

inline constexpr double kSceneLx = 20.0, kSceneLy = 80.0, kSceneR = 1.5;

inline render::FlowField sceneField() {
  render::FlowField f;
  f.nx = 80;  // along
  f.ny = 20;  // across
  f.values.resize(80 * 20);
  for (int j = 0; j < f.ny; ++j) {
    const double s = (j + 0.5) / f.ny;
    for (int i = 0; i < f.nx; ++i) {
      // The deposit at y = 20-32 on the lower wall slows the flow beside it.
      const double slow = (j < 8 && i >= 18 && i < 34) ? 0.35 : 1.0;
      f.values[static_cast<std::size_t>(i + f.nx * j)] = 0.4 * s * (1 - s) * slow;
    }
  }
  return f;
}

// `moved` shifts the first free disc by one radius along the flow.
inline render::DiscSet sceneDiscs(double moved = 0.0) {
  using render::DiscState;
  render::DiscSet d;
  const double r = kSceneR;
  // Free discs in the stream.
  d.add(10.0, 8.0 + moved, r, DiscState::Free);
  d.add(7.0, 45.0, r, DiscState::Free);
  d.add(13.5, 58.0, r, DiscState::Free);
  d.add(11.0, 70.0, r, DiscState::Free);
  d.add(15.0, 30.0, r, DiscState::Free);
  // On the walls.
  for (double y : {5.0, 40.0, 52.0, 55.0, 66.0}) d.add(r, y, r, DiscState::OnWall);
  for (double y : {12.0, 35.0, 61.0, 64.0, 75.0}) d.add(kSceneLx - r, y, r, DiscState::OnWall);
  // A deposit on the lower wall around y = 26: a wall row and a mound on it.
  for (int k = 0; k < 4; ++k) d.add(r, 21.5 + 3.0 * k, r, DiscState::OnWall);
  for (int k = 0; k < 3; ++k) d.add(r + 2.6, 23.0 + 3.0 * k, r, DiscState::Deposit);
  for (int k = 0; k < 2; ++k) d.add(r + 5.2, 24.5 + 3.0 * k, r, DiscState::Deposit);
  d.add(r + 7.8, 26.0, r, DiscState::Deposit);
  return d;
}

// 16 segments of 5 a0; coverage grows from the inlet over 12 rows of 500 t0.
inline render::CoverageHistory sceneCoverage() {
  render::CoverageHistory h;
  h.length = kSceneLy;
  h.timeUnit = "t0";
  for (int k = 0; k < 12; ++k) {
    h.times.push_back(500.0 * k);
    std::vector<double> w0, w1;
    for (int s = 0; s < 16; ++s) {
      const double y = 5.0 * (s + 0.5);
      const double grow = k / 11.0;
      w0.push_back(std::min(
          1.0, grow * (0.9 * std::exp(-std::pow((y - 26.0) / 9.0, 2)) + 0.25 * std::exp(-y / 30.0))));
      w1.push_back(std::min(1.0, grow * grow * 0.5 * std::exp(-std::pow((y - 62.0) / 7.0, 2))));
    }
    h.wall[0].push_back(w0);
    h.wall[1].push_back(w1);
  }
  return h;
}

}  // namespace clogsim::test
