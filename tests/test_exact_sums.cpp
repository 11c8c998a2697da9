// Exact cell sums (solvent.exact_sums) and the decomposed solvent on one
// rank: the sums do not depend on the order of the particles, they agree
// with the floating sums to rounding, and the MPI stepper (here on one rank)
// gives bitwise the state of the one-process integrator. The runs over 2-4
// ranks are tests/mpi/decomposition.sh.
#include <catch2/catch.hpp>
#include <algorithm>
#include <bit>
#include <cmath>
#include <numeric>

#include "TestSupport.h"
#include "io/StateDigest.h"
#include "parallel/DistributedSolvent.h"
#include "sim/FieldAverager.h"
#include "sim/Integrator.h"
#include "sim/Observables.h"
#include "sim/SolventSums.h"

using namespace clogsim;

namespace {

Config wallConfig(bool exact) {
  Config c = test::smallConfig(12, 24, XBoundary::Walls);
  c.solvent.exactSums = exact;
  c.solvent.thermostatInterval = 1;  // the thermostat reads every sum, every step
  c.flow.bodyForce = 0.002;
  c.run.steps = 40;
  return c;
}

// One collision of `p` (no streaming) with the given shift; returns p.
SolventParticles collide(const Config& c, SolventParticles p, std::uint64_t step) {
  SrdCollision col(Channel(c.box), c.solvent);
  const GridShift shift{0.37, 0.61};
  const std::size_t n = p.size();
#pragma omp parallel num_threads(2)
  {
#pragma omp for schedule(static, 1)
    for (int k = 0; k < SrdCollision::kChunks; ++k) {
      std::size_t b, e;
      SrdCollision::chunkRange(k, n, b, e);
      col.binRange(k, p, b, e, shift);
    }
    col.computeRotations(c.run.seed, step);
#pragma omp for
    for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(n); ++i) col.rotate(p, static_cast<std::size_t>(i));
    col.endCollision();
  }
  return p;
}

SolventParticles permuted(const SolventParticles& p, const std::vector<std::size_t>& order) {
  SolventParticles q;
  q.resize(p.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    q.x[i] = p.x[order[i]];
    q.y[i] = p.y[order[i]];
    q.vx[i] = p.vx[order[i]];
    q.vy[i] = p.vy[order[i]];
  }
  return q;
}

}  // namespace

TEST_CASE("Exact cell sums give the same bits in any order of the particles; floating sums do not",
          "[unit][collision][mpi]") {
  for (const bool exact : {true, false}) {
    const Config c = wallConfig(exact);
    const State s = makeInitialState(c);
    std::vector<std::size_t> order(s.solvent.size());
    std::iota(order.begin(), order.end(), 0);
    std::reverse(order.begin(), order.end());
    std::rotate(order.begin(), order.begin() + 101, order.end());
    const SolventParticles a = collide(c, s.solvent, 10), b = collide(c, permuted(s.solvent, order), 10);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < order.size(); ++i)
      differ += a.vx[order[i]] != b.vx[i] || a.vy[order[i]] != b.vy[i];
    INFO("exact sums: " << exact << ", particles whose velocity differs: " << differ);
    if (exact)
      CHECK(differ == 0);
    else
      CHECK(differ > 0);  // the floating sums do see the order: the test can tell them apart
  }
}

TEST_CASE("The floating form of the fast fixed-point rounding is the fixed-point value, bit for bit", "[unit][collision]") {
  // fastRounded (the cell sums' vectorised rounding) against fastFixed / 2^32:
  // random thermal and large velocities, and the exact ties of the rounding
  // (half a unit of 2^-32), which round to even.
  Rng rng(7, RngStream::Collision, 0, 0);
  std::vector<double> v;
  for (int i = 0; i < 200000; ++i) v.push_back((rng.uniform() - 0.5) * (i % 2 ? 8.0 : 1.0e5));
  for (const double k : {0.0, 1.0, 2.0, 3.0, -1.0, -2.0, 12345.0, -98765.0, 4294967295.0})
    v.push_back((k + 0.5) / SrdCollision::kFixedUnit);
  v.insert(v.end(), {0.0, -0.0, 1.0, -1.0, 511.99999999, -511.99999999});
  std::size_t differ = 0;
  for (const double x : v) {
    const double fixed = static_cast<double>(SrdCollision::fastFixed(x)) / SrdCollision::kFixedUnit;
    differ += std::bit_cast<std::uint64_t>(fixed + 0.0) != std::bit_cast<std::uint64_t>(SrdCollision::fastRounded(x) + 0.0);
  }
  CHECK(differ == 0);
  CHECK(SrdCollision::fastRounded(0.5 / SrdCollision::kFixedUnit) == 0.0);  // a tie to even: down
  CHECK(SrdCollision::fastRounded(1.5 / SrdCollision::kFixedUnit) == 2.0 / SrdCollision::kFixedUnit);  // up
}

// The fixed point rounds each v and v^2 to 2^-32 (2.3e-10); the thermostat's
// relative energy about u cancels most of the sum of v^2, which lifts the
// rounding to ~1e-8 in a rescaled velocity (measured: 1.4e-8 at worst here).
TEST_CASE("Exact and floating cell sums collide alike to rounding (1e-7)", "[unit][collision][mpi]") {
  const State s = makeInitialState(wallConfig(false));
  const SolventParticles a = collide(wallConfig(true), s.solvent, 10), b = collide(wallConfig(false), s.solvent, 10);
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max({worst, std::fabs(a.vx[i] - b.vx[i]), std::fabs(a.vy[i] - b.vy[i])});
  INFO("largest velocity difference: " << worst);
  CHECK(worst < 1e-7);
  CHECK(worst > 0.0);
}

TEST_CASE("The decomposed solvent on one rank steps bitwise as the integrator with exact sums", "[mpi]") {
  Config c = wallConfig(true);
  c.solvent.sortInterval = 0;  // the integrator's storage order stays the ids'
  c.output.interval = 10;
  c.output.sampleInterval = 10;
  c.output.vtkInterval = 0;
  c.output.checkpointInterval = 0;
  State serial = makeInitialState(c);
  Integrator integrator(c);
  for (int i = 0; i < 40; ++i) integrator.step(serial);

  Config sorted = c;
  sorted.solvent.sortInterval = 7;  // the stepper sorts its share (ids along) and gathers in id order
  State whole = makeInitialState(sorted);
  DistributedSolvent share(sorted, &whole);
  CHECK(share.gridInterval() == 0);  // no frames, no Catalyst: the outputs read reduced moments
  for (int i = 0; i < 40; ++i) share.step(whole);
  REQUIRE(whole.step == serial.step);
  // Step 40 has a time-series row: the moments the rank reduced give the serial run's flow, bit for bit.
  REQUIRE(whole.sample);
  CHECK(whole.sample->step == 40);
  CHECK(whole.sample->flowStrips.size() == static_cast<std::size_t>(c.box.lx));
  CHECK(whole.sample->cells.empty());  // no VTK fields in this run
  CHECK(whole.solvent.size() == 0);    // rank 0's copy of the start, freed
  const FlowMoments reduced = measureFlow(whole), direct = measureFlow(serial);
  CHECK(reduced.meanVy == direct.meanVy);
  CHECK(reduced.temperature == direct.temperature);
  CHECK(reduced.kinetic == direct.kinetic);
  share.gather(whole);
  CHECK(digestHex(stateDigest(whole.step, whole.solvent, whole.colloids)) ==
        digestHex(stateDigest(serial.step, serial.solvent, serial.colloids)));
  CHECK(whole.solvent.vx == serial.solvent.vx);
}

TEST_CASE("The decomposed solvent refuses floating sums", "[mpi][config]") {
  Config c = wallConfig(false);
  const State s = makeInitialState(c);
  CHECK_THROWS_WITH(DistributedSolvent(c, &s), Catch::Contains("solvent.exact_sums"));
}

TEST_CASE("The decomposed solvent with colloids on one rank steps bitwise as the integrator", "[mpi][colloids]") {
  Config c = wallConfig(true);
  c.box.lx = 16;
  c.box.ly = 40;
  c.colloids.count = 4;
  c.solvent.sortInterval = 0;
  c.output.interval = 10;
  c.output.sampleInterval = 10;
  c.output.vtkInterval = 0;
  c.output.checkpointInterval = 0;
  validate(c);
  State serial = makeInitialState(c);
  REQUIRE(serial.colloids.size() == 4);
  Integrator integrator(c);
  for (int i = 0; i < 40; ++i) integrator.step(serial);

  Config sorted = c;
  sorted.solvent.sortInterval = 7;
  State whole = makeInitialState(sorted);
  DistributedSolvent share(sorted, &whole);
  for (int i = 0; i < 40; ++i) share.step(whole);
  share.gather(whole);
  CHECK(digestHex(stateDigest(whole.step, whole.solvent, whole.colloids)) ==
        digestHex(stateDigest(serial.step, serial.solvent, serial.colloids)));
  CHECK(whole.colloids.x == serial.colloids.x);
}

TEST_CASE("Exact output moments: any split of the particles adds up to the same integers, near the floating sums",
          "[mpi][observables]") {
  Config c = wallConfig(false);
  State s = makeInitialState(c);
  Integrator integrator(c);
  for (int i = 0; i < 20; ++i) integrator.step(s);  // a flow and a sorted storage order
  const int lx = c.box.lx, ly = c.box.ly;
  std::vector<ExactMoments> whole(static_cast<std::size_t>(lx) * ly), split = whole;
  addCellMoments(s.solvent, lx, ly, 0, whole);
  // Three parts in a shuffled order, the last one binned into a band of rows that wraps in y.
  std::vector<std::size_t> order(s.solvent.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::reverse(order.begin(), order.end());
  const SolventParticles q = permuted(s.solvent, order);
  SolventParticles low, high;
  for (std::size_t i = 0; i < q.size(); ++i) {
    SolventParticles& to = q.y[i] < 5.0 || q.y[i] >= ly - 3.0 ? low : high;
    to.x.push_back(q.x[i]);
    to.y.push_back(q.y[i]);
    to.vx.push_back(q.vx[i]);
    to.vy.push_back(q.vy[i]);
  }
  addCellMoments(high, lx, ly, 0, split);
  std::vector<ExactMoments> band(static_cast<std::size_t>(lx) * 8);  // rows ly - 3 ... 4
  addCellMoments(low, lx, ly, ly - 3, band);
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < lx; ++i) {
      ExactMoments& d = split[static_cast<std::size_t>((ly - 3 + j) % ly) * lx + i];
      const ExactMoments& b = band[static_cast<std::size_t>(j) * lx + i];
      d += b;
    }
  bool same = true;
  for (std::size_t k = 0; k < whole.size(); ++k)
    same = same && whole[k].n == split[k].n && whole[k].vx == split[k].vx && whole[k].vy == split[k].vy &&
           whole[k].v2 == split[k].v2;
  CHECK(same);
  std::vector<ExactMoments> outside(static_cast<std::size_t>(lx) * 2);
  CHECK_THROWS_AS(addCellMoments(high, lx, ly, 10, outside), std::logic_error);

  // The exact outputs differ from the floating ones by rounding only (and do differ: the check can fail).
  State e = s;
  e.config.solvent.exactSums = true;
  const FlowMoments fe = measureFlow(e), ff = measureFlow(s);
  CHECK(fe.meanVy == Approx(ff.meanVy).epsilon(1e-9));
  CHECK(fe.temperature == Approx(ff.temperature).epsilon(1e-9));
  FieldAverager ae(e.config), af(s.config);
  ae.sample(e);
  af.sample(s);
  const CellFields xe = ae.average(), xf = af.average();
  double worst = 0.0;
  for (std::size_t k = 0; k < xe.vy.size(); ++k) worst = std::max(worst, std::fabs(xe.vy[k] - xf.vy[k]));
  INFO("largest cell velocity difference, exact - floating: " << worst);
  CHECK(worst < 1e-8);
  CHECK(xe.density == xf.density);
  VelocityProfile pe(c.box, 6), pf(c.box, 6);
  pe.sample(e);
  pf.sample(s);
  for (int b = 0; b < 6; ++b) CHECK(pe.vy(b) == Approx(pf.vy(b)).epsilon(1e-9));
}

TEST_CASE("An MPI run's rank 0 refuses to read moments its ranks did not reduce", "[mpi][observables]") {
  Config c = wallConfig(true);
  State s = makeInitialState(c);
  auto sample = std::make_shared<SolventSample>();
  sample->step = s.step;  // flow strips reduced, no cells
  sample->flowStrips.resize(static_cast<std::size_t>(c.box.lx));
  s.sample = sample;
  CHECK_NOTHROW(measureFlow(s));
  FieldAverager a(c);
  CHECK_THROWS_WITH(a.sample(s), Catch::Contains("did not reduce"));
}

TEST_CASE("A new MPI run builds its slabs of the initial state bitwise as makeInitialState", "[mpi][initial]") {
  Config c = wallConfig(true);
  c.box.lx = 16;
  c.box.ly = 40;
  c.colloids.count = 4;  // the solvent is relocated out of their shells
  c.flow.initialFlow = InitialFlow::Poiseuille;
  validate(c);
  const State whole = makeInitialState(c);
  REQUIRE(whole.colloids.size() == 4);
  const Colloids discs = initialColloids(c);
  CHECK(discs.vy == whole.colloids.vy);  // on the clean-slit profile, like the solvent
  const InitialSolvent one(c, discs);
  REQUIRE(one.size() == whole.solvent.size());
  double x, y, vx, vy;
  one.particle(123, x, y, vx, vy);
  CHECK(x == whole.solvent.x[123]);
  CHECK(vy == whole.solvent.vy[123]);
  DistributedSolvent share(c, DistributedSolvent::FreshStart{});
  State rank0;
  rank0.config = c;
  share.startOutputs(rank0);
  REQUIRE(rank0.sample);  // the first time-series row, without the particles
  CHECK(measureFlow(rank0).meanVy == measureFlow(whole).meanVy);
  share.gather(rank0);
  CHECK(digestHex(stateDigest(0, rank0.solvent, share.colloids())) ==
        digestHex(stateDigest(0, whole.solvent, whole.colloids)));
}

TEST_CASE("Frames and Catalyst under MPI average the whole grid's reduced cell sums, not gathered particles",
          "[mpi][observables]") {
  Config c = wallConfig(true);
  c.solvent.sortInterval = 0;
  c.output.vtkInterval = 0;
  c.output.frameInterval = 20;  // the frames' flow view averages every field sample
  c.output.fieldSampleInterval = 10;
  State serial = makeInitialState(c);
  Integrator integrator(c);
  DistributedSolvent share(c, DistributedSolvent::FreshStart{});
  CHECK(share.gridInterval() == 10);
  State rank0;
  rank0.config = c;
  FieldAverager mine(c), theirs(c);
  for (int i = 0; i < 20; ++i) {
    integrator.step(serial);
    share.step(rank0);
    if ((i + 1) % 10 == 0) {
      REQUIRE(rank0.sample);
      CHECK(rank0.sample->gridCells.size() == static_cast<std::size_t>(c.box.lx * c.box.ly));
      CHECK(rank0.solvent.size() == 0);  // no particle reached rank 0
      mine.sample(rank0);
      theirs.sample(serial);
    }
  }
  const CellFields a = mine.average(), b = theirs.average();
  CHECK(a.samples == 2);
  CHECK(a.vy == b.vy);
  CHECK(a.vorticity == b.vorticity);
  CHECK(a.temperature == b.temperature);
}
