// FieldAverager: hand-computed cell averages of a few particles.
#include <catch2/catch.hpp>

#include "TestSupport.h"
#include "sim/FieldAverager.h"

using namespace clogsim;

namespace {
State tinyState(int lx, int ly) {
  State s;
  s.config = test::smallConfig(lx, ly, XBoundary::Walls);
  return s;
}
void put(State& s, double x, double y, double vx, double vy) {
  SolventParticles& p = s.solvent;
  p.x.push_back(x);
  p.y.push_back(y);
  p.vx.push_back(vx);
  p.vy.push_back(vy);
  p.cell.push_back(0);
}
}  // namespace

TEST_CASE("field averages: velocity, density and temperature of one cell by hand", "[fields]") {
  State s = tinyState(4, 4);
  put(s, 0.2, 0.3, 1.0, 0.0);  // cell (0, 0): v = (1, 0) and (3, 0)
  put(s, 0.7, 0.9, 3.0, 0.0);
  put(s, 2.5, 3.5, 0.0, -1.0);  // cell (2, 3): one particle
  FieldAverager avg(s.config);
  avg.sample(s);
  avg.sample(s);
  const CellFields f = avg.average();
  REQUIRE(f.samples == 2);
  CHECK(f.vx[0] == Approx(2.0));
  CHECK(f.vy[0] == Approx(0.0));
  CHECK(f.speed[0] == Approx(2.0));
  CHECK(f.density[0] == Approx(2.0));  // particles per a0^2, per sample
  // sum |v|^2 - |sum v|^2 / n = 10 - 8 = 2 over n - 1 = 1 dof, two components: kT = m * 2 / 2.
  CHECK(f.temperature[0] == Approx(1.0));
  const std::size_t c = 3 * 4 + 2;
  CHECK(f.vy[c] == Approx(-1.0));
  CHECK(f.density[c] == Approx(1.0));
  CHECK(f.temperature[c] == 0.0);  // one particle: no thermal degree of freedom
  CHECK(f.density[1] == 0.0);
  avg.reset();
  CHECK(avg.average().density[0] == 0.0);
}

TEST_CASE("field averages: a linear shear u_y = x has vorticity 1, also next to the walls", "[fields]") {
  State s = tinyState(4, 4);
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) put(s, i + 0.5, j + 0.5, 0.0, i + 0.5);
  FieldAverager avg(s.config);
  avg.sample(s);
  const CellFields f = avg.average();
  for (double w : f.vorticity) CHECK(w == Approx(1.0));
}

TEST_CASE("field averages survive save and restore exactly", "[fields]") {
  State s = tinyState(4, 4);
  put(s, 1.2, 2.3, 0.1, 0.7);
  put(s, 1.4, 2.1, -0.3, 0.2);
  FieldAverager a(s.config), b(s.config);
  a.sample(s);
  NamedArrays saved;
  a.save(saved, "fields.");
  b.restore(saved, "fields.");
  a.sample(s);
  b.sample(s);
  CHECK(a.average().vx == b.average().vx);
  CHECK(a.average().temperature == b.average().temperature);
  FieldAverager other(test::smallConfig(5, 4, XBoundary::Walls));
  CHECK_THROWS(other.restore(saved, "fields."));
}
