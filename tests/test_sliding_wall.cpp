// The sliding reading of the sticky wall: a bound disc keeps its distance
// from the wall for good and moves along it with the mobility that its own
// thermal motion implies (Einstein: mu = D_parallel / kT, from the same
// system in equilibrium).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>

#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"
#include "TestSupport.h"
#include "colloids/ColloidInsertion.h"
#include "deposits/DepositAnalysis.h"
#include "colloids/SolventRepulsion.h"
#include "colloids/WallPotential.h"
#include "sim/Simulation.h"

using namespace clogsim;

namespace {

// One disc bound at the wall x = 0 of an 8 x 24 slit with the solvent at
// rest. One disc, not several: two bound discs drag each other through the
// fluid by an amount that depends on how far apart they happen to be, which
// wanders slowly, so the drift would measure a pair mobility.
Config slidingConfig(std::uint64_t seed, double force, int discs = 1) {
  Config c = test::smallConfig(8, 24, XBoundary::Walls);
  c.colloids.count = discs;
  c.colloids.wall = WallMode::StickySliding;
  c.colloids.externalForce = force;
  c.run.seed = seed;
  validate(c);
  return c;
}

// Binds disc i at height y just inside the touch distance of a wall.
void bind(State& s, std::size_t i, bool lowWall, double y) {
  const ColloidParams& p = s.config.colloids;
  const WallPotential wall(p.wall, 0.5 * p.diameter, p.epsCS, pairPotential(s.config.colloids));
  const double h = wall.touchDistance() - 0.01;
  s.colloids.x[i] = lowWall ? h : s.config.box.lx - h;
  s.colloids.y[i] = y;
  s.colloids.vx[i] = 0.0;
  s.colloids.state[i] = ColloidState::Wall;
  s.colloids.attachStep[i] = 0;
  relocateSolvent(s.config.box, s.config.run.seed, s.colloids, SolventRepulsion(p.epsCS, p.sigmaCS).reach(), s.solvent);
}

struct Trajectory {
  std::vector<double> y;  ///< unwrapped y, one sample per t0, a0
  bool stayed = true;     ///< bound, at the same x, throughout
};

// The bound disc's unwrapped y, one sample per t0 (10 collisions), after a
// relaxation of 50 t0.
Trajectory boundTrajectory(std::uint64_t seed, double force, int samples) {
  Simulation sim(slidingConfig(seed, force));
  State& s = sim.state();
  bind(s, 0, true, 4.0);
  const double x0 = s.colloids.x[0];
  sim.advance(500);
  Trajectory t;
  double last = s.colloids.y[0], unwrapped = 0.0;
  for (int k = 0; k < samples; ++k) {
    sim.advance(10);
    unwrapped += Box::minimumImage(s.colloids.y[0] - last, s.config.box.ly);
    last = s.colloids.y[0];
    t.y.push_back(unwrapped);
    t.stayed = t.stayed && s.colloids.state[0] == ColloidState::Wall && s.colloids.x[0] == x0;
  }
  return t;
}

}  // namespace

TEST_CASE("a disc bound to a sliding sticky wall moves along it at the Einstein mobility D / kT, and never leaves it",
          "[colloids][sliding]") {
  // Twelve trajectories of 8,000 t0 each way, the seeds shared out between
  // the threads (one simulation per thread; each result depends on its seed
  // only). D_parallel is the mean squared displacement over 2 tau at the lag
  // tau = 100 t0: the slowest flow mode of the slit lives W^2 / (pi^2 nu) =
  // 10 t0 and MSD / 2 tau is flat to 1 % from 75 to 150 t0 here. The drift
  // under F = 1 kT/a0 is the mean displacement over the run time (linear:
  // F = 2 gives a mobility 3 % higher, and heats the disc by 10 %).
  // Expected statistical errors: 3 % on D, 3 % on the drift.
  constexpr int kSeeds = 12, kSamples = 8000, kLag = 100;
  constexpr double kForce = 1.0;
  std::vector<double> msd(kSeeds, 0.0), drift(kSeeds, 0.0);
  std::vector<int> stayed(2 * kSeeds, 0);
#pragma omp parallel for schedule(dynamic)
  for (int k = 0; k < 2 * kSeeds; ++k) {
    const bool forced = k >= kSeeds;
    const int i = k % kSeeds;
    const Trajectory t = boundTrajectory(static_cast<std::uint64_t>(i + 1 + (forced ? 100 : 0)),
                                         forced ? kForce : 0.0, kSamples);
    stayed[k] = t.stayed;
    if (forced) {
      drift[i] = t.y.back() / kSamples;
    } else {
      double sum = 0.0;
      for (int a = 0; a + kLag < kSamples; ++a) sum += std::pow(t.y[a + kLag] - t.y[a], 2);
      msd[i] = sum / (kSamples - kLag);
    }
  }
  double D = 0.0, velocity = 0.0;
  for (int i = 0; i < kSeeds; ++i) {
    D += msd[i] / (2.0 * kLag) / kSeeds;  // a0^2/t0
    velocity += drift[i] / kSeeds;        // a0/t0
  }
  const double predicted = kForce * D / 1.0;  // mu F with mu = D / kT, kT = 1
  INFO("D_parallel = " << D << " a0^2/t0, drift " << velocity << " a0/t0, predicted " << predicted);
  CHECK(std::count(stayed.begin(), stayed.end(), 1) == 2 * kSeeds);
  CHECK(D > 0.0);
  CHECK(velocity == Approx(predicted).epsilon(0.10));
}

TEST_CASE("sliding sticky wall: a free disc that touches the wall is bound, keeps its velocity along the wall, and "
          "counts as deposited",
          "[colloids][sliding]") {
  Config c = slidingConfig(3, 0.0, 2);
  Simulation sim(c);
  State& s = sim.state();
  s.colloids.x[0] = 1.62;
  s.colloids.y[0] = 6.0;
  s.colloids.vx[0] = -1.0;
  s.colloids.vy[0] = 0.5;
  bind(s, 1, false, 18.0);
  s.colloids.state[0] = ColloidState::Free;  // bind() placed disc 1 only; disc 0 heads for the wall
  relocateSolvent(s.config.box, s.config.run.seed, s.colloids, SolventRepulsion(c.colloids.epsCS, c.colloids.sigmaCS).reach(), s.solvent);
  for (int t = 0; t < 300 && s.colloids.state[0] == ColloidState::Free; ++t) sim.advance(1);
  REQUIRE(s.colloids.state[0] == ColloidState::Wall);
  CHECK(s.colloids.vx[0] == 0.0);
  const double x = s.colloids.x[0], y = s.colloids.y[0];
  sim.advance(300);
  CHECK(s.colloids.x[0] == x);
  CHECK(s.colloids.y[0] != y);  // it slides
  const DepositSummary d = DepositAnalysis(Channel(c.box), c.colloids).analyse(s.colloids);
  CHECK(d.state[0] == DepositState::OnWall);
  CHECK(d.state[1] == DepositState::OnWall);
}
