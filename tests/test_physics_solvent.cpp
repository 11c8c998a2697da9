// Physics of the SRD solvent against analytic numbers (SPEC section 3).
#include <omp.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "TestSupport.h"
#include "core/Units.h"
#include "sim/Observables.h"
#include "sim/Simulation.h"
#include "solvent/SrdTheory.h"

using namespace clogsim;

TEST_CASE("periodic box without thermostat conserves momentum and energy over 1000 steps", "[physics]") {
  Config c = test::smallConfig(30, 30, XBoundary::Periodic);
  c.solvent.thermostat = Thermostat::None;
  Simulation sim(c);
  for (std::size_t i = 0; i < sim.state().solvent.size(); ++i) sim.state().solvent.vx[i] += 0.2;  // net flow
  const FlowMoments f0 = measureFlow(sim.state());
  const double e0 = test::kineticEnergy(sim.state().solvent);
  sim.advance(1000);
  const FlowMoments f1 = measureFlow(sim.state());
  const double p0 = std::hypot(f0.px, f0.py);
  CHECK(std::hypot(f1.px - f0.px, f1.py - f0.py) / p0 < 1e-10);
  CHECK(std::fabs(test::kineticEnergy(sim.state().solvent) - e0) / e0 < 1e-10);
}

TEST_CASE("from equal speeds, 200 collisions give a Maxwell-Boltzmann v_x distribution", "[physics]") {
  for (Thermostat th : {Thermostat::None, Thermostat::MaxwellBoltzmannScaling}) {
    Config c = test::smallConfig(50, 50, XBoundary::Periodic);
    c.solvent.initialVelocities = InitialVelocities::EqualSpeed;
    c.solvent.thermostat = th;
    Simulation sim(c);
    // Before: a far-from-Gaussian (arcsine) distribution, which the test must reject.
    CHECK(test::ksNormalPValue(sim.state().solvent.vx, 1.0) < 1e-6);
    sim.advance(200);
    const SolventParticles& p = sim.state().solvent;
    double v2 = 0;
    for (std::size_t i = 0; i < p.size(); ++i) v2 += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
    v2 /= static_cast<double>(p.size());
    INFO("thermostat " << (th == Thermostat::None ? "none" : "mbs") << ": <v^2> = " << v2);
    CHECK(test::ksNormalPValue(p.vx, 1.0) > 0.01);
    CHECK(std::fabs(v2 - 2.0) < 0.02);
  }
}

TEST_CASE("Poiseuille flow: viscosity within 3 % of the analytic value, slip below 2 %", "[physics]") {
  // A narrow, long channel (W = 20, L = 400) keeps the slowest hydrodynamic
  // mode short-lived (tau = W^2 / (pi^2 nu) ~ 60 t0), so the profile averages
  // well in a few seconds. The virtual-particle wall rule leaves a slip length
  // b = v(0) / v'(0) of about 0.2 a0 (Lamura-type walls; see the note in
  // WallFiller.h); the slip relative to the centre line is 4b / W, checked
  // for the default 75-cell capillary and reported for W = 20.
  const int W = 20;
  for (double alpha : {90.0, 130.0}) {
    Config c = test::smallConfig(W, 400, XBoundary::Walls);
    c.solvent.alphaDeg = alpha;
    const double nu = srd_theory::kinematicViscosity(5.0, 1.0, 1.0, 0.1, units::degToRad(alpha));
    c.solvent.bodyForce = 8.0 * nu * 0.3 / (W * W);  // centre-line velocity 0.3
    c.validate();
    Simulation sim(c);
    const double tau = W * W / (M_PI * M_PI * nu) / c.solvent.dt;  // steps
    sim.advance(static_cast<std::int64_t>(8 * tau));                 // from rest to steady
    VelocityProfile prof(c.box, W);
    double temperature = 0;
    const int samples = 5000;
    for (int i = 0; i < samples; ++i) {
      sim.advance(5);
      prof.sample(sim.state());
      if (i % 50 == 0) temperature += measureFlow(sim.state()).temperature / (samples / 50);
    }
    const ParabolaFit fit = prof.fit(c.solvent.bodyForce);
    const double slipLength = 0.5 * (fit.at(0.0) / fit.c1 - fit.at(W) / (fit.c1 + 2 * fit.c2 * W));
    const double slip75 = 4.0 * slipLength / 75.0;
    WARN("Poiseuille W = " << W << ", alpha " << alpha << ": nu fitted " << fit.viscosity << ", analytic " << nu
                           << " (" << 100 * (fit.viscosity / nu - 1) << " %); slip " << fit.slipLow << " / "
                           << fit.slipHigh << ", slip length " << slipLength << " a0 -> " << 100 * slip75
                           << " % in the 75-cell channel; kT " << temperature);
    CHECK(std::fabs(fit.viscosity / nu - 1.0) < 0.03);
    CHECK(slipLength > 0.0);
    CHECK(slipLength < 0.3);
    CHECK(slip75 < 0.02);
    CHECK(std::fabs(fit.slipLow - fit.slipHigh) < 0.02);  // both walls alike
    CHECK(temperature == Approx(1.0).epsilon(0.005));
  }
}

namespace {

// Mean-square displacement of every particle after each of `steps` steps.
std::vector<double> msdSeries(const Config& c, int steps) {
  Simulation sim(c);
  const SolventParticles& p = sim.state().solvent;
  const std::size_t n = p.size();
  std::vector<double> ux(p.x), uy(p.y), x0(p.x), y0(p.y), px(p.x), py(p.y);  // unwrapped, start, previous
  std::vector<double> series;
  for (int s = 1; s <= steps; ++s) {
    sim.advance(1);
    double m = 0;
    for (std::size_t i = 0; i < n; ++i) {
      ux[i] += Box::minimumImage(p.x[i] - px[i], c.box.lx);
      uy[i] += Box::minimumImage(p.y[i] - py[i], c.box.ly);
      px[i] = p.x[i];
      py[i] = p.y[i];
      m += (ux[i] - x0[i]) * (ux[i] - x0[i]) + (uy[i] - y0[i]) * (uy[i] - y0[i]);
    }
    series.push_back(m / static_cast<double>(n));
  }
  return series;
}

}  // namespace

TEST_CASE("self-diffusion from the mean-square displacement matches the molecular-chaos value", "[physics]") {
  // The analytic D assumes molecular chaos, which holds when the mean free
  // path is about a cell (lambda = 1: dt = 1). D = slope of MSD / 4 in 2-D,
  // taken between 10 and 30 collisions (past the first-step transient).
  Config c = test::smallConfig(40, 40, XBoundary::Periodic);
  c.solvent.sortInterval = 0;  // keep particle identity
  c.solvent.dt = 1.0;
  c.validate();
  const std::vector<double> msd = msdSeries(c, 30);
  const double D = (msd[29] - msd[9]) / (4.0 * 20.0 * c.solvent.dt);
  const double analytic = srd_theory::selfDiffusion(5.0, 1.0, 1.0, 1.0, units::degToRad(90.0));
  INFO("D measured " << D << ", analytic " << analytic);
  CHECK(std::fabs(D / analytic - 1.0) < 0.05);
}

TEST_CASE("self-diffusion at the study's dt = 0.1 (lambda = 0.1): correlated collisions", "[physics][report]") {
  // At lambda = 0.1 << a0 particles meet the same cell mates again and 2-D
  // hydrodynamic tails build up: D is well above the molecular-chaos 0.0748
  // (Ripoll et al. 2005). Reported, and bounded from below by the analytic value.
  Config c = test::smallConfig(40, 40, XBoundary::Periodic);
  c.solvent.sortInterval = 0;
  const std::vector<double> msd = msdSeries(c, 200);
  const double D = (msd[199] - msd[99]) / (4.0 * 100.0 * c.solvent.dt);
  const double analytic = srd_theory::selfDiffusion(5.0, 1.0, 1.0, 0.1, units::degToRad(90.0));
  WARN("SRD self-diffusion at dt = 0.1, alpha = 90: D = " << D << " (molecular chaos " << analytic << ")");
  CHECK(D > analytic);
}

TEST_CASE("same seed on 1 and 2 threads gives a bitwise identical state after 100 steps", "[physics][threads]") {
  Config c = test::smallConfig(40, 60, XBoundary::Walls);
  c.solvent.bodyForce = 0.001;
  c.solvent.sortInterval = 7;
  auto runWith = [&](int threads) {
    omp_set_num_threads(threads);
    Simulation sim(c);
    sim.advance(100);
    return sim.state().solvent;
  };
  const SolventParticles a = runWith(1), b = runWith(2);
  omp_set_num_threads(omp_get_num_procs());
  REQUIRE(a.size() == b.size());
  CHECK(a.x == b.x);
  CHECK(a.y == b.y);
  CHECK(a.vx == b.vx);
  CHECK(a.vy == b.vy);
}
