// Streaming and bounce-back against hand calculations; the grid shift.
#include <catch2/catch.hpp>
#include <cmath>

#include "TestSupport.h"
#include "sim/Integrator.h"
#include "solvent/CellList.h"
#include "solvent/Streaming.h"

using namespace clogsim;

TEST_CASE("free streaming with a body force follows r + v t + g t^2/2", "[unit][streaming]") {
  Box box{10, 10, XBoundary::Walls};
  double x = 5.0, y = 9.9, vx = 0.3, vy = 1.5;
  streamParticle(x, y, vx, vy, Channel(box), {0.1, 2.0});
  CHECK(x == Approx(5.03).margin(1e-15));
  CHECK(y == Approx(9.9 + 0.15 + 0.01 - 10.0).margin(1e-14));  // wrapped through y = Ly
  CHECK(vx == 0.3);
  CHECK(vy == Approx(1.7).margin(1e-15));
}

TEST_CASE("a particle crossing a wall is bounced back as the hand calculation says", "[unit][streaming]") {
  Box box{10, 20, XBoundary::Walls};
  SECTION("lower wall, no force") {
    // Reaches x = 0 after 0.04; reversed, it streams 0.06 back: x = 0.3 * 0.06.
    double x = 0.012, y = 5.0, vx = -0.3, vy = 0.5;
    streamParticle(x, y, vx, vy, Channel(box), {0.1, 0.0});
    CHECK(x == Approx(0.018).margin(1e-15));
    CHECK(y == Approx(5.0 + 0.5 * 0.04 - 0.5 * 0.06).margin(1e-15));
    CHECK(vx == 0.3);
    CHECK(vy == -0.5);
  }
  SECTION("upper wall, with a body force") {
    // tc = 0.05: y(tc) = 1 + 0.2*0.05 + 0.5*1*0.05^2, vy(tc) = 0.25; then v -> -v(tc).
    double x = 9.98, y = 1.0, vx = 0.4, vy = 0.2;
    const double g = 1.0, tc = 0.05, rest = 0.05;
    streamParticle(x, y, vx, vy, Channel(box), {0.1, g});
    const double yc = 1.0 + 0.2 * tc + 0.5 * g * tc * tc, vyc = 0.2 + g * tc;
    CHECK(x == Approx(10.0 - 0.4 * rest).margin(1e-14));
    CHECK(y == Approx(yc - vyc * rest + 0.5 * g * rest * rest).margin(1e-14));
    CHECK(vx == -0.4);
    CHECK(vy == Approx(-vyc + g * rest).margin(1e-15));
  }
  SECTION("periodic x wraps instead") {
    Box bulk{10, 20, XBoundary::Periodic};
    double x = 0.012, y = 5.0, vx = -0.3, vy = 0.0;
    streamParticle(x, y, vx, vy, Channel(bulk), {0.1, 0.0});
    CHECK(x == Approx(10.0 - 0.018).margin(1e-14));
    CHECK(vx == -0.3);
  }
}

TEST_CASE("the grid shift covers 0 to 1 in each axis uniformly", "[unit][grid]") {
  const Config c = test::smallConfig(4, 4, XBoundary::Walls);
  const Integrator in(c);
  const int n = 20000, bins = 10;
  int hx[bins] = {}, hy[bins] = {};
  double minx = 1, maxx = 0, miny = 1, maxy = 0;
  for (int s = 0; s < n; ++s) {
    const GridShift g = in.gridShift(static_cast<std::uint64_t>(s));
    REQUIRE(g.sx >= 0.0);
    REQUIRE(g.sx < 1.0);
    REQUIRE(g.sy >= 0.0);
    REQUIRE(g.sy < 1.0);
    minx = std::min(minx, g.sx);
    maxx = std::max(maxx, g.sx);
    miny = std::min(miny, g.sy);
    maxy = std::max(maxy, g.sy);
    ++hx[static_cast<int>(g.sx * bins)];
    ++hy[static_cast<int>(g.sy * bins)];
  }
  CHECK(minx < 1e-3);
  CHECK(maxx > 1 - 1e-3);
  CHECK(miny < 1e-3);
  CHECK(maxy > 1 - 1e-3);
  for (int b = 0; b < bins; ++b) {  // 2000 expected per bin, sd ~ 42
    CHECK(std::abs(hx[b] - n / bins) < 200);
    CHECK(std::abs(hy[b] - n / bins) < 200);
  }
}

TEST_CASE("cells of the shifted grid: wall-cut columns and periodic wrap", "[unit][grid]") {
  const Box walls{5, 4, XBoundary::Walls}, bulk{5, 4, XBoundary::Periodic};
  const CellList gw{Channel(walls)}, gp{Channel(bulk)};
  CHECK(gw.columns() == 6);
  CHECK(gp.columns() == 5);
  const GridShift s{0.25, 0.5};
  CHECK(gw.cellOf(0.1, 0.1, s) == 0u);         // column 0, row 0
  CHECK(gw.cellOf(4.9, 3.7, s) == 0u * 6 + 5);  // column 5 = Lx (wall-cut), row wraps to 0
  CHECK(gp.cellOf(4.9, 3.7, s) == 0u);          // periodic: column wraps to 0 as well
  CHECK(gw.fluidFraction(0, s) == 0.75);
  CHECK(gw.fluidFraction(5, s) == 0.25);
  CHECK(gw.fluidFraction(2, s) == 1.0);
}
