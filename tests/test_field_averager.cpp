// FieldAverager: hand-computed cell averages of a few particles; the 3-D
// slot's SlotFieldAverager over a region.
#include <catch2/catch.hpp>

#include "TestSupport.h"
#include "sim/FieldAverager.h"
#include "sim/SlotRun.h"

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

// The 3-D slot's averager over a region (an MPI rank's piece with its
// margins) keeps the same sums as the whole grid's, cell for cell.
TEST_CASE("3-D field sums over a region: the whole grid's, block for block; a particle outside is refused",
          "[fields][srd3d]") {
  const SlotBox box{4, 8, 6, true, false};  // walls in x, periodic z
  const Slot slot(box);
  SolventParticles3 p;
  auto add = [&](double x, double y, double z, double vx, double vy, double vz) {
    p.x.push_back(x), p.y.push_back(y), p.z.push_back(z);
    p.vx.push_back(vx), p.vy.push_back(vy), p.vz.push_back(vz);
  };
  add(1.5, 7.5, 5.5, 0.5, -0.25, 1.0);  // row 7 and layer 5: the region's margins, wrapped
  add(2.5, 0.5, 0.5, 1.0, 2.0, 3.0);
  add(0.5, 2.5, 2.5, -1.0, 0.0, 0.5);
  SlotFieldAverager whole(box);
  whole.sample(slot, p, true);
  // Rows -1..2 and layers -1..3 (periodic: rows 7, 0, 1, 2 and layers 5, 0, 1, 2, 3).
  const SlotFieldRegion region{-1, 4, -1, 5};
  SlotFieldAverager part(box, region);
  part.sample(slot, p, true);
  const SlotFieldBlocks all(box, SlotFieldRegion::whole(box));
  NamedArrays saved;
  whole.save(saved);
  for (const SlotFieldRegion b : {region, SlotFieldRegion{7, 1, 5, 1}, SlotFieldRegion{0, 3, 0, 4}}) {
    // The block through the whole grid's arrays equals it through the region's.
    const SlotFields fw = whole.average(1.0, &b), fp = part.average(1.0, &b);
    REQUIRE(fw.vx.size() == static_cast<std::size_t>(4 * b.rows * b.layers));
    CHECK(fw.vx == fp.vx);
    CHECK(fw.density == fp.density);
    CHECK(fw.temperature == fp.temperature);
    CHECK(fp.row0 == b.row0);
    CHECK(fp.layer0 == b.layer0);
  }
  const SlotFieldRegion cornerCell{7, 1, 5, 1};
  const SlotFields corner = part.average(1.0, &cornerCell);  // cell (1, 7, 5) holds the first
  CHECK(corner.density[1] == 1.0);
  CHECK(corner.vx[1] == Approx(0.5));
  CHECK(all.take(saved.at("slot_fields.n"), SlotFieldRegion{7, 1, 5, 1})[1] == 1.0);
  // Row 5 lies outside the region.
  SolventParticles3 outside;
  outside.x = {1.0}, outside.y = {5.5}, outside.z = {1.0}, outside.vx = {0.0}, outside.vy = {0.0}, outside.vz = {0.0};
  CHECK_THROWS_AS(part.sample(slot, outside, true), std::logic_error);
}
