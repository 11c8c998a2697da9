// Colloid MD and its coupling to the solvent, against conservation laws and
// equipartition (docs/MODEL.md section 3, ).
#include <omp.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"
#include "TestSupport.h"
#include "colloids/ColloidDynamics.h"
#include "colloids/ColloidInsertion.h"
#include "deposits/DepositAnalysis.h"
#include "sim/Simulation.h"

using namespace clogsim;

namespace {

// Small systems run on one thread: there OpenMP barriers, not work, set the
// time (badly so on a shared machine). Thread independence has its own test.
struct OneThread {
  int before = omp_get_max_threads();
  OneThread() { omp_set_num_threads(1); }
  ~OneThread() { omp_set_num_threads(before); }
};

Config colloidConfig(int lx, int ly, XBoundary xb, int count, double eps = 10.0) {
  Config c = test::smallConfig(lx, ly, xb);
  c.colloids.count = count;
  c.colloids.epsCC = eps;
  validate(c);
  return c;
}

double kinetic(const Colloids& c) {
  double e = 0;
  for (std::size_t i = 0; i < c.size(); ++i) e += 0.5 * c.mass[i] * (c.vx[i] * c.vx[i] + c.vy[i] * c.vy[i]);
  return e;
}

void totalMomentum(const State& s, double& px, double& py) {
  px = py = 0.0;
  const double m = s.config.solvent.mass;
  for (std::size_t i = 0; i < s.solvent.size(); ++i) {
    px += m * s.solvent.vx[i];
    py += m * s.solvent.vy[i];
  }
  for (std::size_t i = 0; i < s.colloids.size(); ++i) {
    px += s.colloids.mass[i] * s.colloids.vx[i];
    py += s.colloids.mass[i] * s.colloids.vy[i];
  }
}

// Smallest colloid-solvent distance and colloid-colloid distance, all pairs.
void closest(const State& s, double& solvent, double& pair) {
  const Box& b = s.config.box;
  auto dist2 = [&](double x1, double y1, double x2, double y2) {
    double dx = x1 - x2;
    if (!b.walls()) dx = Box::minimumImage(dx, b.lx);
    const double dy = Box::minimumImage(y1 - y2, b.ly);
    return dx * dx + dy * dy;
  };
  const Colloids& c = s.colloids;
  solvent = pair = 1e300;
  for (std::size_t i = 0; i < c.size(); ++i) {
    for (std::size_t j = 0; j < s.solvent.size(); ++j)
      solvent = std::min(solvent, dist2(c.x[i], c.y[i], s.solvent.x[j], s.solvent.y[j]));
    for (std::size_t j = i + 1; j < c.size(); ++j) pair = std::min(pair, dist2(c.x[i], c.y[i], c.x[j], c.y[j]));
  }
  solvent = std::sqrt(solvent);
  pair = std::sqrt(pair);
}

// Moves colloid i and clears its new shell of solvent.
void place(State& s, std::size_t i, double x, double y, double vx, double vy) {
  s.colloids.x[i] = x;
  s.colloids.y[i] = y;
  s.colloids.vx[i] = vx;
  s.colloids.vy[i] = vy;
  const SolventRepulsion cs(s.config.colloids.epsCS, s.config.colloids.sigmaCS);
  relocateSolvent(s.config.box, s.config.run.seed, s.colloids, cs.reach(), s.solvent);
}

}  // namespace

namespace {

struct EnergyRun {
  double drift;     ///< |median of the last tenth - median of the first tenth| of (E(t) - E(0)) / scale
  double endDrift;  ///< |E(end) - E(0)| / scale
  double worst;     ///< max |E(t) - E(0)| / scale
};

double median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// 10 discs in a periodic 16 x 16 box (area fraction 28 %), eps_cc = 20, no
// solvent: they meet, bond and unbind. 1e5 MD steps of dt_c / nmd, the pair
// forces in `inner` substeps of each; errors relative to the energy scale
// E_kin + |E_pot| at the start.
EnergyRun colloidsAlone(int nmd, int inner, int& bondedSamples) {
  Config c = colloidConfig(16, 16, XBoundary::Periodic, 10, 20.0);
  c.colloids.mdSteps = nmd;
  c.colloids.pairSubsteps = inner;
  Colloids col = insertColloids(c.box, c.solvent, c.colloids, c.run.seed);
  ColloidDynamics md(Channel(c.box), c.solvent, c.colloids, bodyForce(c));
  SolventParticles none;
  const std::vector<std::uint32_t> nobody;
  const double e0 = kinetic(col) + md.colloidEnergy(col);
  const double scale = kinetic(col) + std::fabs(md.colloidEnergy(col));
  DepositAnalysis deposits(Channel(c.box), c.colloids);
  EnergyRun r{0, 0, 0};
  bondedSamples = 0;
  const int intervals = 100000 / nmd;
  std::vector<double> error;  // (E(t) - E(0)) / scale after every interval
  for (int step = 0; step < intervals; ++step) {
    md.beginInterval(col);
    md.integrate(col, none, nobody, static_cast<std::int64_t>(step) * nmd);
    error.push_back((kinetic(col) + md.colloidEnergy(col) - e0) / scale);
    r.worst = std::max(r.worst, std::fabs(error.back()));
    if (step % 50 == 0) bondedSamples += deposits.analyse(col).bonds > 0;
  }
  r.endDrift = std::fabs(error.back());
  // Drift: the systematic change, free of the transient errors of close
  // encounters, which come and go with each encounter (velocity Verlet's
  // shadow energy): medians over the first and the last tenth of the run.
  const auto tenth = static_cast<std::ptrdiff_t>(error.size() / 10);
  r.drift = std::fabs(median({error.end() - tenth, error.end()}) - median({error.begin(), error.begin() + tenth}));
  CHECK(md.marginViolations() == 0);
  return r;
}

}  // namespace

TEST_CASE("colloids alone, eps_cc = 20: energy drift below 1e-4 over 1e5 MD steps", "[colloids][md]") {
  // Velocity Verlet's error is set by the stiffest motion: two discs falling
  // into the 20 kT well hit the k_R = 12 core at ~1.5 a0/t0 (h omega ~ 0.24
  // at h = 0.01). Plain Verlet at the production dt_MD = 0.01 gives excursions
  // of ~4 % of the energy scale during encounters and an offset of ~1e-3 per
  // bond formed. The pair and wall forces therefore run in
  // colloids.pair_substeps = 4 inner steps (r-RESPA, ColloidDynamics.h), and
  // at dt_MD = 0.01 the drift over 1e5 steps is below 1e-4.
  int bonded = 0, b1 = 0, b2 = 0;
  const EnergyRun r = colloidsAlone(10, 4, bonded);  // the defaults
  const EnergyRun r1 = colloidsAlone(10, 1, b1), r2 = colloidsAlone(10, 2, b2);
  INFO("dt_MD = 0.01, pair substeps 4 / 2 / 1: drift " << r.drift << ", " << r2.drift << ", " << r1.drift
                                                       << "; end drift " << r.endDrift << ", " << r2.endDrift << ", "
                                                       << r1.endDrift << "; worst excursion " << r.worst << ", "
                                                       << r2.worst << ", " << r1.worst << "; samples with bonds "
                                                       << bonded << ", " << b2 << ", " << b1);
  // The drift is the systematic change (medians of the first and last tenth).
  // Seeds 1-5 give 0.6-5.4e-5; the instantaneous error at the last step
  // (endDrift) is up to 2.5e-4 when that step falls in an encounter.
  CHECK(r.drift < 1e-4);
  CHECK(r.worst < 1e-2);
  CHECK(r1.worst / r2.worst > 2.0);  // second order in the inner step: the error is the integrator's, not a bug
  CHECK(r2.worst / r.worst > 2.0);
  CHECK(r1.drift > 2.0 * r.drift);
  CHECK(bonded > 0);  // the well was visited
}

TEST_CASE("colloids + solvent, periodic, no thermostat: momentum conserved to 1e-9 over 1000 steps",
          "[colloids][md]") {
  const OneThread one;
  Config c = colloidConfig(24, 24, XBoundary::Periodic, 6);
  c.solvent.thermostat = Thermostat::None;
  Simulation sim(c);
  State& s = sim.state();
  for (double& v : s.solvent.vx) v += 0.2;  // a net flow, so that "relative" means something
  for (double& v : s.colloids.vx) v += 0.2;
  double px0, py0, px1, py1;
  totalMomentum(s, px0, py0);
  sim.advance(1000);
  totalMomentum(s, px1, py1);
  const double p0 = std::hypot(px0, py0);
  INFO("P0 = (" << px0 << ", " << py0 << "), P1 = (" << px1 << ", " << py1 << ")");
  CHECK(std::hypot(px1 - px0, py1 - py0) / p0 < 1e-9);
  // The colloids did exchange momentum with the solvent.
  double pc = 0;
  for (std::size_t i = 0; i < s.colloids.size(); ++i) pc += s.colloids.mass[i] * s.colloids.vx[i];
  CHECK(std::fabs(pc - 0.2 * 6 * discMass(c.colloids, c.solvent)) > 1e-3);
}

TEST_CASE("default system, 1e4 MD steps: no solvent inside 1.2 of a centre, no overlapping colloids",
          "[colloids][md]") {
  const OneThread one;  // 1000 steps take ~5 s on one core; a busy second core only slows it down
  Config c;  // the full default capillary, 4 % colloids, sticky walls, a weak flow
  c.colloids.areaFraction = 0.04;
  c.flow.bodyForce = 1e-4;
  c.run.progress = ProgressMode::Never;
  validate(c);
  Simulation sim(c);
  REQUIRE(sim.state().colloids.size() == 191);
  sim.advance(1000);
  double solvent, pair;
  closest(sim.state(), solvent, pair);
  INFO("closest solvent " << solvent << ", closest pair " << pair << ", near solvent per step "
                          << sim.integrator().colloidDynamics()->meanNear());
  CHECK(solvent > 1.2);
  CHECK(pair > 0.9 * c.colloids.diameter);
  CHECK(sim.integrator().colloidDynamics()->marginViolations() == 0);
}

TEST_CASE("one colloid in a periodic solvent: <M V_x^2> = <M V_y^2> = kT within 5 % (equipartition)",
          "[colloids][md]") {
  // Brownian motion from the coupling alone: no thermostat acts on the disc.
  // Its velocity forgets in M / zeta ~ 2 t0, so 1e5 collisions give ~3,000
  // independent samples per component: 1.7 % statistical error.
  const OneThread one;
  Config c = colloidConfig(20, 20, XBoundary::Periodic, 1);
  Simulation sim(c);
  sim.advance(500);
  const State& s = sim.state();
  double sumX = 0.0, sumY = 0.0;
  const int samples = 100000;
  for (int t = 0; t < samples; ++t) {
    sim.advance(1);
    sumX += s.colloids.mass[0] * s.colloids.vx[0] * s.colloids.vx[0];
    sumY += s.colloids.mass[0] * s.colloids.vy[0] * s.colloids.vy[0];
  }
  // Total momentum is conserved (zero): each component's share of kT is 1 - M / M_total.
  const double mtot = static_cast<double>(s.solvent.size()) * c.solvent.mass + discMass(c.colloids, c.solvent);
  const double expected = c.solvent.kT * (1.0 - discMass(c.colloids, c.solvent) / mtot);
  INFO("<M V_x^2> = " << sumX / samples << ", <M V_y^2> = " << sumY / samples << " kT (expected " << expected
                      << "), i.e. <M V^2/2> per degree of freedom " << 0.25 * (sumX + sumY) / samples << " kT");
  CHECK(std::fabs(sumX / samples / expected - 1.0) < 0.05);
  CHECK(std::fabs(sumY / samples / expected - 1.0) < 0.05);
}

TEST_CASE("two discs at contact with eps_cc = 50 stay bonded for 1e5 MD steps", "[colloids][md]") {
  const OneThread one;
  Config c = colloidConfig(20, 20, XBoundary::Periodic, 2, 50.0);
  Simulation sim(c);
  State& s = sim.state();
  place(s, 0, 8.45, 10.0, 0.0, 0.0);
  place(s, 1, 11.55, 10.0, 0.0, 0.0);
  const double bond = pairPotential(c.colloids).bondDistance();
  double widest = 0.0;
  for (int t = 0; t < 10000; ++t) {
    sim.advance(1);
    widest = std::max(widest, std::hypot(Box::minimumImage(s.colloids.x[0] - s.colloids.x[1], c.box.lx),
                                         Box::minimumImage(s.colloids.y[0] - s.colloids.y[1], c.box.ly)));
  }
  INFO("widest separation " << widest << ", bond distance " << bond);
  CHECK(widest < bond);
}

TEST_CASE("a sticky wall immobilises a colloid that reaches it, for good", "[colloids][md]") {
  const OneThread one;
  Config c = colloidConfig(20, 20, XBoundary::Walls, 2);
  Simulation sim(c);
  State& s = sim.state();
  // Heading for the wall at x = 0, 0.1 from the sticky distance 2^(1/24) R:
  // from further away the solvent film can turn it back (lubrication).
  place(s, 0, 1.65, 10.0, -1.0, 0.0);
  place(s, 1, 10.0, 3.0, 0.0, 0.0);
  std::string path;
  for (int t = 0; t < 3000 && s.colloids.state[0] == ColloidState::Free; t += 10) {
    sim.advance(10);
    path += std::to_string(s.colloids.x[0]) + " ";
  }
  INFO("x of the disc every 10 steps: " << path);
  REQUIRE(s.colloids.state[0] == ColloidState::Wall);
  const double x = s.colloids.x[0], y = s.colloids.y[0];
  const std::int64_t when = s.colloids.attachStep[0];
  CHECK(when > 0);
  CHECK(s.colloids.vx[0] == 0.0);
  CHECK(x < 1.6);
  sim.advance(200);
  CHECK(s.colloids.x[0] == x);
  CHECK(s.colloids.y[0] == y);
  CHECK(s.colloids.attachStep[0] == when);
  const DepositSummary d = DepositAnalysis(Channel(c.box), c.colloids).analyse(s.colloids);
  CHECK(d.state[0] == DepositState::OnWall);
  CHECK(d.deposited >= 1);
}

TEST_CASE("deposit bookkeeping: bonds, clusters, deposits, coverage and blockage", "[colloids][deposits]") {
  Config c = colloidConfig(12, 60, XBoundary::Walls, 1);
  c.box.lx = 12;
  c.colloids.wall = WallMode::Repulsive;
  c.colloids.coverageSegments = 6;  // segments of 10 a0
  Colloids col;
  // A chain across the gap at y = 15: touches both walls (touch distance 2^(1/24) 1.5 = 1.544).
  for (double x : {1.5, 4.6, 7.7}) col.add(x, 15.0, 35.0, 1.5);
  col.add(10.5, 15.0, 35.0, 1.5);  // 2.8 from its neighbour (bonded), 1.5 from the wall at 12
  col.add(6.0, 40.0, 35.0, 1.5);   // a free disc
  col.add(1.5, 55.0, 35.0, 1.5);   // alone on the low wall
  const DepositSummary d = DepositAnalysis(Channel(c.box), c.colloids).analyse(col);
  CHECK(d.bonds == 3);
  CHECK(d.clusters == 3);
  CHECK(d.largestCluster == 4);
  CHECK(d.blocked);
  CHECK(d.onWall == 3);
  CHECK(d.deposited == 5);
  CHECK(d.free == 1);
  CHECK(d.state[1] == DepositState::InDeposit);
  CHECK(d.state[4] == DepositState::Free);
  // Low wall: discs at y = 15 and 55 each shadow 3 a0 of a 10 a0 segment.
  REQUIRE(d.coverageLow.size() == 6);
  CHECK(d.coverageLow[1] == Approx(0.3).margin(0.01));
  CHECK(d.coverageLow[5] == Approx(0.3).margin(0.01));
  CHECK(d.coverageLow[0] == 0.0);
  CHECK(d.coverageHigh[1] == Approx(0.3).margin(0.01));
  // The chain leaves 0.1 a0 slits between its chords at y = 15 (3.0 to 3.1
  // and 6.1 to 6.2; the last two overlap): the narrowest open width.
  CHECK(d.openWidth == Approx(0.1).margin(1e-6));
  col.x[3] = 9.0;  // off the high wall: no longer blocked
  const DepositSummary off = DepositAnalysis(Channel(c.box), c.colloids).analyse(col);
  CHECK_FALSE(off.blocked);
  // The moved disc is still bonded to the chain (1.3 from its neighbour),
  // so still deposited: the gap runs from its chord's end at 10.5 to the wall.
  CHECK(off.openWidth == Approx(1.5).margin(1e-6));
  Colloids none;
  none.add(6.0, 40.0, 35.0, 1.5);  // a free disc does not narrow the channel
  CHECK(DepositAnalysis(Channel(c.box), c.colloids).analyse(none).openWidth == 12.0);
}

TEST_CASE("near test: the vectorised pass marks exactly the particles within reach of a colloid",
          "[colloids][md]") {
  // The pass rules cells out by a distance bound; a particle just inside its
  // reach r_cs + margin + |v| dt + |g| dt^2 / 2 of a colloid must still be
  // marked, one just outside must not: particles on the ring of their reach,
  // and particles on the cell edge nearest to a colloid (where the bound is
  // tight), with the speed that puts them just inside or outside.
  Config c = colloidConfig(30, 60, XBoundary::Walls, 12);
  c.flow.bodyForce = 0.002;
  State s = makeInitialState(c);
  const Channel channel(c.box);
  ColloidDynamics md(channel, c.solvent, c.colloids, bodyForce(c));
  md.beginInterval(s.colloids);
  const Colloids& col = s.colloids;
  const double dt = c.solvent.dt, g = std::fabs(bodyForce(c));
  SolventParticles p = s.solvent;
  std::size_t inside = 0;
  for (std::size_t i = 0; i < col.size(); ++i)
    for (int a = 0; a < 24; ++a)
      for (const double v : {0.0, 0.7, 2.5, 6.0})
        for (const double side : {1.0 - 1e-9, 1.0 + 1e-9}) {
          const double reach = md.solventRepulsion().reach() + md.margin() + v * dt + 0.5 * g * dt * dt;
          const double th = 0.2618 * a + 0.1 * static_cast<double>(i), d = reach * side;
          const double x = col.x[i] + d * std::cos(th);
          if (x <= 0.0 || x >= channel.lx()) continue;
          const double y = Box::wrap(col.y[i] + d * std::sin(th), channel.ly());
          p.x.push_back(x);
          p.y.push_back(y);
          p.vx.push_back(v * std::cos(3.0 * th));
          p.vy.push_back(v * std::sin(3.0 * th));
          inside += side < 1.0;
        }
  const double base = md.solventRepulsion().reach() + md.margin() + 0.5 * g * dt * dt;
  for (std::size_t i = 0; i < col.size(); ++i)
    for (int m = 1; m <= 4; ++m)
      for (const double side : {1.0 - 1e-9, 1.0 + 1e-9})
        for (int axis = 0; axis < 2; ++axis) {
          // The lower edge of the row (or left edge of the column) m cells beyond the centre's.
          const double d = (axis == 0 ? std::floor(col.y[i]) - col.y[i] : std::floor(col.x[i]) - col.x[i]) + m;
          const double v = (d * side - base) / dt;
          const double x = axis == 0 ? col.x[i] : col.x[i] + d;
          if (v < 0.0 || v * dt > 0.9 || x <= 0.0 || x >= channel.lx()) continue;
          p.x.push_back(x);
          p.y.push_back(axis == 0 ? Box::wrap(col.y[i] + d, channel.ly()) : col.y[i]);
          p.vx.push_back(0.6 * v);
          p.vy.push_back(0.8 * v);
          inside += side < 1.0;
        }
  std::vector<std::uint8_t> flags(p.x.size());
  md.markNear(p.x.data(), p.y.data(), p.vx.data(), p.vy.data(), p.x.size(), flags.data());
  std::size_t marked = 0, wrong = 0;
  for (std::size_t j = 0; j < p.x.size(); ++j) {
    const double speed = std::hypot(p.vx[j], p.vy[j]);
    const double reach = md.solventRepulsion().reach() + md.margin() + speed * dt + 0.5 * g * dt * dt;
    bool within = false;  // the definition, over every colloid
    for (std::size_t i = 0; i < col.size(); ++i) within = within || channel.distance2(p.x[j], p.y[j], col.x[i], col.y[i]) < reach * reach;
    wrong += (flags[j] != 0) != within;
    marked += flags[j];
  }
  CHECK(inside > 500);
  CHECK(marked > inside);
  CHECK(wrong == 0);
}

TEST_CASE("colloids: same seed on 1 and 2 threads gives a bitwise identical state after 100 steps",
          "[colloids][threads]") {
  Config c = colloidConfig(30, 40, XBoundary::Walls, 8);
  c.flow.bodyForce = 0.001;
  c.solvent.sortInterval = 7;
  const State a = test::stateAfter(c, 100, 1), b = test::stateAfter(c, 100, 2);
  CHECK(a.solvent.x == b.solvent.x);
  CHECK(a.solvent.y == b.solvent.y);
  CHECK(a.solvent.vx == b.solvent.vx);
  CHECK(a.solvent.vy == b.solvent.vy);
  CHECK(a.colloids.x == b.colloids.x);
  CHECK(a.colloids.y == b.colloids.y);
  CHECK(a.colloids.vx == b.colloids.vx);
  CHECK(a.colloids.vy == b.colloids.vy);
}

namespace {

struct Shot {
  bool threw = false;
  std::string message;
  bool bounced = false;
  double e0 = 0, e1 = 0;   ///< solvent + disc energy before and after, kT
  double p0 = 0, dp = 0;   ///< |P| before, |P(after) - P(before)|
  double closest = 1e300;  ///< smallest distance seen at the end of an interval
  std::int64_t substepped = 0;
  int maxK = 1;
};

// One solvent particle fired head-on (along +x) at a heavy free disc (M = 1e6)
// in a periodic 20 x 20 box, entering the 48-24 shell part-way through an MD
// step of dt_MD = dtc / nmd. Intervals run until it has left the shell again.
Shot fire(double speed, double dtc, int nmd, int maxSubsteps) {
  Config c = colloidConfig(20, 20, XBoundary::Periodic, 1);
  c.solvent.dt = dtc;
  c.colloids.mdSteps = nmd;
  validate(c);
  ColloidDynamics md(Channel(c.box), c.solvent, c.colloids, bodyForce(c));
  md.setMaxSubsteps(maxSubsteps);
  const double m = c.solvent.mass, M = 1e6, rc = md.solventRepulsion().reach(), h = md.dtMd();
  Colloids col;
  col.add(10.0, 10.0, M, 1.5);
  SolventParticles p;
  p.resize(1);
  p.x[0] = 10.0 - rc - 2.37 * speed * h;
  p.y[0] = 10.0;
  p.vx[0] = speed;
  p.vy[0] = 0.0;
  const std::vector<std::uint32_t> near{0};
  auto energy = [&] {
    return 0.5 * m * (p.vx[0] * p.vx[0] + p.vy[0] * p.vy[0]) +
           0.5 * M * (col.vx[0] * col.vx[0] + col.vy[0] * col.vy[0]) + md.couplingEnergy(col, p);
  };
  Shot r;
  r.e0 = energy();
  r.p0 = m * speed;
  try {
    for (int t = 0; t < 2000 && !r.bounced; ++t) {
      md.beginInterval(col);
      md.integrate(col, p, near, static_cast<std::int64_t>(t) * nmd);
      const double d = std::hypot(p.x[0] - col.x[0], p.y[0] - col.y[0]);
      r.closest = std::min(r.closest, d);
      r.bounced = d > rc && p.vx[0] < 0.0;
    }
  } catch (const std::exception& e) {
    r.threw = true;
    r.message = e.what();
  }
  r.e1 = energy();
  r.dp = std::hypot(m * p.vx[0] + M * col.vx[0] - r.p0, m * p.vy[0] + M * col.vy[0]);
  r.substepped = md.substeppedParticles();
  r.maxK = md.maxSubstepsUsed();
  return r;
}

}  // namespace

TEST_CASE("sub-cycling: a solvent particle fired at a disc at 8, 12 and 20 a0/t0 bounces back at md_steps = 10",
          "[colloids][md][substep]") {
  for (const double v : {8.0, 12.0, 20.0}) {
    // The production step (dt_c = 0.1, N_MD = 10), and the same dt_MD = 0.01
    // one MD step per interval, to see the closest approach step by step.
    const Shot r = fire(v, 0.1, 10, ColloidDynamics::kMaxSubsteps);
    const Shot fine = fire(v, 0.01, 1, ColloidDynamics::kMaxSubsteps);
    INFO("v = " << v << ": " << r.message << " energy " << r.e0 << " -> " << r.e1 << ", momentum change " << r.dp
                << " of " << r.p0 << ", closest approach (every MD step) " << fine.closest
                << ", sub-cycled particle-steps " << r.substepped << ", largest k " << r.maxK);
    REQUIRE_FALSE(r.threw);
    REQUIRE_FALSE(fine.threw);
    CHECK(r.bounced);
    CHECK(fine.bounced);
    CHECK(std::fabs(r.e1 - r.e0) / r.e0 < 1e-3);
    CHECK(std::fabs(fine.e1 - fine.e0) / fine.e0 < 1e-3);
    CHECK(r.dp / r.p0 < 1e-9);  // the colloid took exactly the impulse the substeps gave
    CHECK(fine.closest > 1.2);
    CHECK(r.substepped > 0);
  }
}

TEST_CASE("sub-cycling off: the same shot at 12 and 20 a0/t0 blows up or breaks energy conservation",
          "[colloids][md][substep]") {
  // The control: at dt_MD = 0.01 plain velocity Verlet cannot resolve the
  // 48-24 wall (h omega ~ 0.37 v > 2 for v > 5 a0/t0).
  for (const double v : {12.0, 20.0}) {
    const Shot r = fire(v, 0.1, 10, 1);
    INFO("v = " << v << ": " << r.message << " energy " << r.e0 << " -> " << r.e1 << ", bounced " << r.bounced);
    CHECK((r.threw || !r.bounced || std::fabs(r.e1 - r.e0) / r.e0 > 1e-2));
    CHECK(r.substepped == 0);
  }
}
