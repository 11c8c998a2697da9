// The 3-D deposit bookkeeping (deposits/SphereDeposits.h) on hand-placed
// spheres: states, clusters, the blocked rule across both pairs of walls,
// the open fraction of the narrowest cross-section and the wall coverage
// against areas computed by hand.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "colloids/ColloidParams.h"
#include "deposits/SphereDeposits.h"

using namespace clogsim;

namespace {

// The area a disc of radius r loses beyond a straight edge at distance d < r from its centre.
double clipped(double r, double d) { return r * r * std::acos(d / r) - d * std::sqrt(r * r - d * d); }

// A slot 9 x 20 x 6 with walls on both pairs, and an inverted T of spheres
// 3.1 a0 apart (bonded: the default bond distance is 3.22 a0) at y = 5:
// along z = 1.4 at x = 1.4, 4.5, 7.6 (touching x = 0, z = 0 and x = Lx), and
// one at x = 4.5, z = 4.5 (touching z = Lz: 6 - 4.5 < 1.54); one more bonded
// to the top one along y, and one alone in the middle.
Spheres invertedT() {
  Spheres s;
  for (double x : {1.4, 4.5, 7.6}) s.add(x, 5.0, 1.4, 100.0, 1.5);
  s.add(4.5, 5.0, 4.5, 100.0, 1.5);
  s.add(4.5, 8.1, 4.5, 100.0, 1.5);   // bonded to the top one: in the deposit
  s.add(4.5, 15.0, 3.0, 100.0, 1.5);  // alone: free
  return s;
}

}  // namespace

TEST_CASE("3-D deposits: states, clusters and the blocked rule", "[deposits][spheres3d]") {
  const Slot slot(SlotBox{9, 20, 6, true, true});
  ColloidParams params;
  params.count = 6;
  const SphereDeposits deposits(slot, params);
  Spheres s = invertedT();
  SphereDepositSummary d = deposits.analyse(s);
  CHECK(d.bonds == 4);
  CHECK(d.clusters == 2);
  CHECK(d.largestCluster == 5);
  CHECK(d.onWall == 5);  // the top one, and the one beside it along y, touch z = Lz
  CHECK(d.perWall[0] == 1);
  CHECK(d.perWall[1] == 1);
  CHECK(d.perWall[2] == 3);
  CHECK(d.perWall[3] == 2);
  CHECK(d.deposited == 5);
  CHECK(d.free == 1);
  CHECK(d.state[5] == DepositState::Free);
  CHECK(d.blocked);
  // The spheres at the top lowered off the wall z = Lz (still bonded): the
  // deposit spans x but not z, so it does not block.
  s.z[3] = s.z[4] = 4.3;
  d = deposits.analyse(s);
  CHECK(d.perWall[3] == 0);
  CHECK(d.state[3] == DepositState::InDeposit);
  CHECK_FALSE(d.blocked);
  // Sticky-bound spheres count on their nearest wall even when they sit beyond the touch distance.
  s.z[5] = 4.0;
  s.state[5] = ColloidState::Wall;
  d = deposits.analyse(s);
  CHECK(d.perWall[3] == 1);
}

TEST_CASE("3-D deposits: open fraction and wall coverage against the areas by hand", "[deposits][spheres3d]") {
  Slot slot(SlotBox{10, 20, 6, true, true});
  ColloidParams params;
  params.count = 3;
  params.coverageSegments = 10;
  Spheres s;
  // Three spheres on the wall z = 0 at y = 5.25 (a section plane), 3.3 a0 apart in x.
  for (double x : {1.4, 4.7, 8.0}) s.add(x, 5.25, 1.4, 100.0, 1.5);
  s.state.assign(3, ColloidState::Wall);
  const SphereDepositSummary d = SphereDeposits(slot, params).analyse(s);
  const double R = 1.5, disc = std::numbers::pi * R * R;
  // The section through their centres: three discs, each clipped by the wall
  // z = 0 it sits 1.4 above, the first also by x = 0 (the corner lies beyond
  // both clipped parts: sqrt(2) 1.4 > R); x = 8 + 1.5 stays inside x = 10.
  const double coveredSection = 3.0 * disc - 3.0 * clipped(R, 1.4) - clipped(R, 1.4);
  CHECK(d.narrowestY == Approx(5.25));
  CHECK(d.openFraction == Approx(1.0 - coveredSection / 60.0).margin(0.01));
  // Their shadow on the wall z = 0: the same discs, clipped at x = 0 only (x = 8 + 1.5 < 10).
  const double shadow = 3.0 * disc - clipped(R, 1.4);
  double sum = 0.0;
  for (double c : d.coverage[2]) sum += c * (20.0 / 10.0) * 10.0;
  CHECK(sum == Approx(shadow).epsilon(0.03));
  // The first also touches x = 0 (1.4 < 1.54): its shadow there, clipped by z = 0; none on x = Lx.
  double sumX0 = 0.0;
  for (double c : d.coverage[0]) sumX0 += c * (20.0 / 10.0) * 6.0;
  CHECK(sumX0 == Approx(disc - clipped(R, 1.4)).epsilon(0.03));
  for (double c : d.coverage[1]) CHECK(c == 0.0);
  CHECK(d.coverage[3].size() == 10);
}
