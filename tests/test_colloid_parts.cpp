// The named parts of the colloid MD, each on its own: the reach list finds
// exactly the colloids within its radius, the linked-cell pair forces equal a
// brute-force sum, and the wall binding follows each wall reading's rule.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>

#include "TestSupport.h"
#include "colloids/PairForces.h"
#include "colloids/ReachList.h"
#include "colloids/WallBinding.h"
#include "core/Random.h"

using namespace clogsim;

namespace {

// n discs of radius 1.5 placed at random (overlaps allowed: only geometry here).
Colloids randomDiscs(const Box& box, std::size_t n, std::uint64_t seed) {
  Colloids c;
  Rng rng(seed, RngStream::InitPosition, 0, 1);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = box.walls() ? 1.6 + (box.lx - 3.2) * rng.uniform() : box.lx * rng.uniform();
    c.add(x, box.ly * rng.uniform(), 35.0, 1.5);
  }
  return c;
}

}  // namespace

TEST_CASE("reach list: a point meets exactly the colloids within the radius, across periodic edges",
          "[unit][colloids][reach]") {
  for (XBoundary xb : {XBoundary::Walls, XBoundary::Periodic}) {
    const Box box{20, 30, xb};
    const Channel ch(box);
    const CellList cells(ch);
    const Colloids c = randomDiscs(box, 25, 11);
    const double radius = 2.7;
    ReachList reach(cells);
    reach.build(c, radius);
    Rng rng(5, RngStream::InitPosition, 0, 2);
    int met = 0;
    for (int k = 0; k < 4000; ++k) {
      const double x = box.lx * rng.uniform(), y = box.ly * rng.uniform();
      std::set<std::uint32_t> expected, found;
      for (std::size_t i = 0; i < c.size(); ++i)
        if (ch.distance2(x, y, c.x[i], c.y[i]) < radius * radius) expected.insert(static_cast<std::uint32_t>(i));
      reach.forEach(c, x, y, [&](std::uint32_t i, double dx, double dy, double r2) {
        CHECK(std::fabs(dx * dx + dy * dy - r2) < 1e-12);
        if (r2 < radius * radius) found.insert(i);
      });
      CHECK(found == expected);
      if (reach.none(x, y)) CHECK(expected.empty());
      met += static_cast<int>(expected.size());
    }
    CHECK(met > 1000);  // the points did meet colloids, also near the periodic edges
  }
}

TEST_CASE("pair forces: linked cells equal the brute-force sum, pair forces cancel", "[unit][colloids][pairs]") {
  const Box box{30, 60, XBoundary::Walls};
  const Channel ch(box);
  ColloidParams p;
  p.epsCC = 10.0;
  const DoubleYukawa pair = pairPotential(p);
  const WallPotential wall(WallMode::Coated, 1.5, p.epsCS, pair);
  const double external = 0.25;
  PairForces forces(ch, pair, wall, external);
  REQUIRE(forces.linkedCells());
  // Discs packed densely enough that many pairs sit inside the cut-off.
  Colloids c;
  Rng rng(3, RngStream::InitPosition, 0, 3);
  for (int i = 0; i < 120; ++i) c.add(1.2 + 27.6 * rng.uniform(), 60.0 * rng.uniform(), 35.0, 1.5);
  std::vector<double> fx, fy;
  forces.compute(c, fx, fy);
  std::vector<double> bx(c.size(), 0.0), by(c.size(), external);
  int pairs = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const double h0 = ch.wallDistance(c.x[i], 0), h1 = ch.wallDistance(c.x[i], 1);
    if (h0 < wall.reach()) bx[i] += wall.force(h0);
    if (h1 < wall.reach()) bx[i] -= wall.force(h1);
    for (std::size_t j = 0; j < c.size(); ++j) {
      if (j == i) continue;
      double dx, dy;
      ch.separation(c.x[i], c.y[i], c.x[j], c.y[j], dx, dy);
      const double f = pair.forceOverR(dx * dx + dy * dy);
      bx[i] += f * dx;
      by[i] += f * dy;
      if (f != 0.0 && j > i) ++pairs;
    }
  }
  CHECK(pairs > 50);
  double sy = 0, scale = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    scale = std::max(scale, std::fabs(bx[i]) + std::fabs(by[i]));
    CHECK(fx[i] == Approx(bx[i]).margin(1e-9 * (1.0 + std::fabs(bx[i]))));
    CHECK(fy[i] == Approx(by[i]).margin(1e-9 * (1.0 + std::fabs(by[i]))));
    sy += fy[i] - external;
  }
  // In y only the pair forces act: they cancel (f_ji = -f_ij) to rounding.
  CHECK(std::fabs(sy) < 1e-9 * scale * static_cast<double>(c.size()));
}

TEST_CASE("wall binding: each wall reading's rule for a disc that touches a wall", "[unit][colloids][wall]") {
  const Box box{20, 40, XBoundary::Walls};
  const Channel ch(box);
  const double touch = 1.6;
  auto oneDisc = [](double x) {
    Colloids c;
    c.add(x, 10.0, 35.0, 1.5);
    c.vx[0] = -0.2;
    c.vy[0] = 0.3;
    return c;
  };
  SECTION("sticky: bound and immobilised") {
    const WallBinding b(ch, WallMode::Sticky, touch);
    Colloids c = oneDisc(1.5);
    b.capture(c, 0, 77);
    CHECK(c.state[0] == ColloidState::Wall);
    CHECK(c.attachStep[0] == 77);
    CHECK(c.vx[0] == 0.0);
    CHECK(c.vy[0] == 0.0);
    CHECK(b.motion(c, 0) == WallBinding::Motion::Fixed);
    b.capture(c, 0, 90);  // a bound disc keeps its attach step
    CHECK(c.attachStep[0] == 77);
  }
  SECTION("sticky_sliding: bound across, free along the wall") {
    const WallBinding b(ch, WallMode::StickySliding, touch);
    Colloids c = oneDisc(box.lx - 1.55);  // the other wall
    b.capture(c, 0, 5);
    CHECK(c.state[0] == ColloidState::Wall);
    CHECK(c.vx[0] == 0.0);
    CHECK(c.vy[0] == 0.3);
    CHECK(b.slides());
    CHECK(b.motion(c, 0) == WallBinding::Motion::AlongWall);
  }
  SECTION("a disc beyond the touch distance stays free; coated walls and periodic x bind nothing") {
    Colloids far = oneDisc(touch + 0.01);
    WallBinding(ch, WallMode::Sticky, touch).capture(far, 0, 1);
    CHECK(far.state[0] == ColloidState::Free);
    CHECK(WallBinding(ch, WallMode::Sticky, touch).motion(far, 0) == WallBinding::Motion::Free);
    Colloids coated = oneDisc(1.0);
    WallBinding(ch, WallMode::Coated, touch).capture(coated, 0, 1);
    CHECK(coated.state[0] == ColloidState::Free);
    Colloids periodic = oneDisc(1.0);
    WallBinding(Channel(Box{20, 40, XBoundary::Periodic}), WallMode::Sticky, touch).capture(periodic, 0, 1);
    CHECK(periodic.state[0] == ColloidState::Free);
  }
}
