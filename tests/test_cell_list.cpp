// The cell list's sort and the wall filler, each on cases worked by hand or
// against the distribution they must produce.
#include <catch2/catch.hpp>
#include <cmath>
#include <set>
#include <tuple>

#include "TestSupport.h"
#include "core/Random.h"
#include "solvent/CellList.h"
#include "solvent/WallFiller.h"

using namespace clogsim;

TEST_CASE("the fixed grid: a point's cell, clamped at the box edges", "[unit][grid]") {
  const CellList cl{Channel(Box{4, 3, XBoundary::Walls})};
  CHECK(cl.fixedCellCount() == 12u);
  CHECK(cl.fixedCellOf(0.0, 0.0) == 0u);
  CHECK(cl.fixedCellOf(3.5, 2.5) == 2u * 4 + 3);
  CHECK(cl.fixedCellOf(4.0, 1.2) == 1u * 4 + 3);  // on the wall x = Lx: the last column
  CHECK(cl.fixedCellOf(-1e-12, 0.5) == 0u);
}

TEST_CASE("the sort orders particles by fixed cell, stably, and keeps every particle", "[unit][grid][sort]") {
  const Box box{5, 4, XBoundary::Walls};
  CellList cl{Channel(box)};
  SolventParticles p;
  p.resize(300);
  Rng rng(7, RngStream::InitPosition, 0, 0);
  std::multiset<std::tuple<double, double, double, double>> before;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.x[i] = box.lx * rng.uniform();
    p.y[i] = box.ly * rng.uniform();
    p.vx[i] = static_cast<double>(i);  // the original index, to check stability
    p.vy[i] = rng.normal();
    before.insert({p.x[i], p.y[i], p.vx[i], p.vy[i]});
  }
  p.x[5] = 4.0;  // a particle left on the wall by bounce-back
  before.clear();
  for (std::size_t i = 0; i < p.size(); ++i) before.insert({p.x[i], p.y[i], p.vx[i], p.vy[i]});
  cl.sort(p);
  std::multiset<std::tuple<double, double, double, double>> after;
  for (std::size_t i = 0; i < p.size(); ++i) after.insert({p.x[i], p.y[i], p.vx[i], p.vy[i]});
  CHECK(after == before);  // a permutation, rows moved whole
  const auto& start = cl.cellStart();
  REQUIRE(start.size() == cl.fixedCellCount() + 1);
  CHECK(start.front() == 0u);
  CHECK(start.back() == p.size());
  for (std::size_t c = 0; c < cl.fixedCellCount(); ++c) {
    for (std::uint32_t i = start[c]; i < start[c + 1]; ++i) {
      CHECK(cl.fixedCellOf(p.x[i], p.y[i]) == c);
      if (i > start[c]) CHECK(p.vx[i] > p.vx[i - 1]);  // stable: original order within a cell
    }
  }
}

TEST_CASE("wall filler: nothing for full or empty cells, M - n particles otherwise", "[unit][wall]") {
  Rng rng(1, RngStream::WallFill, 0, 0);
  CHECK(fillWallCell(5.0, 5.0, 1.0, 1.0, 0.0, rng).count == 0.0);
  CHECK(fillWallCell(7.0, 5.0, 1.0, 1.0, 0.0, rng).count == 0.0);
  CHECK(fillWallCell(0.0, 5.0, 1.0, 1.0, 0.0, rng).count == 0.0);
  CHECK(fillWallCell(2.0, 5.0, 1.0, 1.0, 0.0, rng).count == 3.0);
}

TEST_CASE("wall filler: the summed momentum has the rest and mirror rules' mean and variance", "[unit][wall]") {
  // n = 2 real particles of M = 5: 3 virtual ones of mass 2, kT = 1.5.
  const double n = 2, M = 5, m = 2, kT = 1.5, uWall = 0.4;
  const WallReference front{0.1, 0.3, 12.0};
  const int draws = 40000;
  for (const bool mirror : {false, true}) {
    double sx = 0, sy = 0, sxx = 0, syy = 0;
    for (int k = 0; k < draws; ++k) {
      Rng rng(3, RngStream::WallFill, static_cast<std::uint64_t>(k), 0);
      const VirtualFill f = fillWallCell(n, M, m, kT, uWall, rng, mirror ? &front : nullptr);
      sx += f.px;
      sy += f.py;
      sxx += f.px * f.px;
      syy += f.py * f.py;
    }
    const double mx = sx / draws, my = sy / draws;
    const double vx = sxx / draws - mx * mx, vy = syy / draws - my * my;
    const double count = M - n;
    // rest: mean count m (0, u_wall); mirror: count m (-u_x, 2 u_wall - u_y),
    // variance count m kT reduced by (1 - count / front.count).
    const double ex = mirror ? -count * m * front.ux : 0.0;
    const double ey = count * m * (mirror ? 2 * uWall - front.uy : uWall);
    const double var = count * m * kT * (mirror ? 1.0 - count / front.count : 1.0);
    INFO((mirror ? "mirror" : "rest"));
    const double se = std::sqrt(var / draws);
    CHECK(std::fabs(mx - ex) < 4 * se);
    CHECK(std::fabs(my - ey) < 4 * se);
    CHECK(vx == Approx(var).epsilon(0.03));  // 4 standard errors of a variance from 40000 draws
    CHECK(vy == Approx(var).epsilon(0.03));
  }
}
