// Exact cell sums (solvent.exact_sums) and the decomposed solvent on one
// rank: the sums do not depend on the order of the particles, they agree
// with the floating sums to rounding, and the MPI stepper (here on one rank)
// gives bitwise the state of the one-process integrator. The runs over 2-4
// ranks are tests/mpi/decomposition.sh.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "TestSupport.h"
#include "io/StateDigest.h"
#include "parallel/DistributedSolvent.h"
#include "sim/Integrator.h"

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
  CHECK(share.gatherInterval() == 10);
  for (int i = 0; i < 40; ++i) share.step(whole);
  REQUIRE(whole.step == serial.step);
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
  CHECK(digestHex(stateDigest(whole.step, whole.solvent, whole.colloids)) ==
        digestHex(stateDigest(serial.step, serial.solvent, serial.colloids)));
  CHECK(whole.colloids.x == serial.colloids.x);
}
