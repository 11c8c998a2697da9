// Physics of the SRD solvent against analytic numbers (docs/MODEL.md section 3).
#include <omp.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"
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

namespace {

struct PoiseuilleResult {
  ParabolaFit fit;
  double nu = 0;           ///< analytic kinematic viscosity
  double slipLength = 0;   ///< v(0) / v'(0), mean of both walls, a0
  double temperature = 0;  ///< mean over the samples, kT
};

// Poiseuille flow of a W x L channel from rest: 8 lifetimes of the slowest
// mode (tau = W^2 / (pi^2 nu)) to reach steady state, then `samples` profiles
// 5 steps apart. The centre-line velocity is 0.3 a0/t0.
PoiseuilleResult poiseuille(int W, int L, double alpha, WallFill wall, int samples) {
  Config c = test::smallConfig(W, L, XBoundary::Walls);
  c.solvent.alphaDeg = alpha;
  c.solvent.wallFill = wall;
  PoiseuilleResult r;
  r.nu = srd_theory::kinematicViscosity(5.0, 1.0, 1.0, 0.1, units::degToRad(alpha));
  c.flow.bodyForce = 8.0 * r.nu * 0.3 / (W * W);
  validate(c);
  Simulation sim(c);
  const double tau = W * W / (M_PI * M_PI * r.nu) / c.solvent.dt;  // steps
  sim.advance(static_cast<std::int64_t>(8 * tau));
  VelocityProfile prof(c.box, W);
  for (int i = 0; i < samples; ++i) {
    sim.advance(5);
    prof.sample(sim.state());
    if (i % 50 == 0) r.temperature += measureFlow(sim.state()).temperature / ((samples + 49) / 50);
  }
  r.fit = prof.fit(bodyForce(c));
  r.slipLength = 0.5 * (r.fit.at(0.0) / r.fit.c1 - r.fit.at(W) / (r.fit.c1 + 2 * r.fit.c2 * W));
  return r;
}

}  // namespace

TEST_CASE("Poiseuille flow: viscosity within 3 % of the analytic value, slip below 2 %", "[physics]") {
  // A narrow, long channel (W = 20, L = 400): the slowest hydrodynamic mode
  // lives only tau = W^2 / (pi^2 nu) ~ 60 t0, so 2500 t0 of averaging hold
  // ~40 independent profiles and the fit is good to about 1 %. (At W = 30
  // the same cost gives ~2 % noise; slip is relatively larger at small W.)
  // Mirror wall fill (the default).
  for (double alpha : {90.0, 130.0}) {
    const PoiseuilleResult r = poiseuille(20, 400, alpha, WallFill::Mirror, 5000);
    WARN("Poiseuille W = 20, alpha " << alpha << ": nu fitted " << r.fit.viscosity << ", analytic " << r.nu << " ("
                                     << 100 * (r.fit.viscosity / r.nu - 1) << " %); slip " << r.fit.slipLow << " / "
                                     << r.fit.slipHigh << "; kT " << r.temperature);
    CHECK(std::fabs(r.fit.viscosity / r.nu - 1.0) < 0.03);
    CHECK(std::fabs(r.fit.slipLow) < 0.02);
    CHECK(std::fabs(r.fit.slipHigh) < 0.02);
    CHECK(r.temperature == Approx(1.0).epsilon(0.005));
  }
}

TEST_CASE("walls with virtual particles at rest leave a slip length of about 0.2 a0", "[physics]") {
  // Lamura et al.'s rule (wall_fill = rest), kept as an option: its slip is the
  // reason the mirror rule is the default (see WallFiller.h).
  const PoiseuilleResult rest = poiseuille(20, 400, 90.0, WallFill::Rest, 3000);
  WARN("rest walls, W = 20: slip length " << rest.slipLength << " a0, slip " << rest.fit.slipLow << " / "
                                          << rest.fit.slipHigh << ", nu " << rest.fit.viscosity);
  CHECK(rest.slipLength > 0.1);
  CHECK(rest.slipLength < 0.3);
  CHECK(std::fabs(rest.fit.viscosity / rest.nu - 1.0) < 0.03);  // the slip does not change the curvature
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
  validate(c);
  const std::vector<double> msd = msdSeries(c, 30);
  const double D = (msd[29] - msd[9]) / (4.0 * 20.0 * c.solvent.dt);
  const double analytic = srd_theory::selfDiffusion(5.0, 1.0, 1.0, 1.0, units::degToRad(90.0));
  INFO("D measured " << D << ", analytic " << analytic);
  CHECK(std::fabs(D / analytic - 1.0) < 0.05);
}

// At the study's dt = 0.1 the mean free path is lambda = 0.1 a0: particles
// keep their cell mates for several collisions, molecular chaos holds only
// for the first two, and the running D(t) then grows as ln t, the 2-D
// hydrodynamic tail. The analytic 0.0748 is not the long-time D of this fluid.
// Both regimes are checked here
// against their own theory, on 160 x 160 (128,000 particles).
TEST_CASE("self-diffusion at dt = 0.1: molecular chaos over the first two collisions", "[physics]") {
  Config c = test::smallConfig(160, 160, XBoundary::Periodic);
  c.solvent.sortInterval = 0;
  const std::vector<double> msd = msdSeries(c, 3);
  const double alpha = units::degToRad(90.0);
  for (int n = 1; n <= 3; ++n) {
    const double mc = srd_theory::molecularChaosMsd(n, 5.0, 1.0, 1.0, 0.1, alpha);
    INFO("MSD after " << n << " collisions " << msd[static_cast<std::size_t>(n - 1)] << ", molecular chaos " << mc);
    // n = 1 is free flight; n = 2 tests the velocity memory of one collision
    // (gamma = 0.199 at M = 5, 90 deg); from n = 3 on, re-collisions add.
    if (n <= 2) CHECK(std::fabs(msd[static_cast<std::size_t>(n - 1)] / mc - 1.0) < 0.015);
    else CHECK(msd[2] / mc - 1.0 > 0.015);
  }
}

TEST_CASE("self-diffusion at dt = 0.1: D(t) grows as B ln t with the 2-D long-time-tail amplitude", "[physics]") {
  Config c = test::smallConfig(160, 160, XBoundary::Periodic);
  c.solvent.sortInterval = 0;
  const int steps = 600;  // t = 60 t0, well before the box cuts the tail off (L^2 / (4 pi^2 nu) ~ 900 t0)
  const std::vector<double> msd = msdSeries(c, steps);
  // Running D(t) from centred slopes of MSD / 4 over 2 t0, fitted as A + B ln t on t = 2 .. 58 t0.
  std::vector<double> lnT, d;
  for (int n = 20; n + 10 <= steps; n += 10) {
    lnT.push_back(std::log(n * c.solvent.dt));
    d.push_back((msd[static_cast<std::size_t>(n + 9)] - msd[static_cast<std::size_t>(n - 11)]) / (4.0 * 20 * c.solvent.dt));
  }
  const test::LineFit fit = test::fitLine(lnT, d);
  const double nu = srd_theory::kinematicViscosity(5.0, 1.0, 1.0, 0.1, units::degToRad(90.0));
  const double dLate = d.back();
  const double B = srd_theory::longTimeTailAmplitude2d(1.0, 5.0, dLate, nu);
  const double mc = srd_theory::selfDiffusion(5.0, 1.0, 1.0, 0.1, units::degToRad(90.0));
  INFO("D(t) = " << fit.intercept << " + " << fit.slope << " ln t; mode coupling B = " << B << "; D(58 t0) = " << dLate
                 << ", molecular chaos " << mc);
  CHECK(std::fabs(fit.slope / B - 1.0) < 0.2);
  CHECK(dLate > 1.5 * mc);  // the tail, not noise: D(58 t0) ~ 0.13
}

TEST_CASE("same seed on 1 and 2 threads gives a bitwise identical state after 100 steps", "[physics][threads]") {
  Config c = test::smallConfig(40, 60, XBoundary::Walls);
  c.flow.bodyForce = 0.001;
  c.solvent.sortInterval = 7;
  const SolventParticles a = test::stateAfter(c, 100, 1).solvent, b = test::stateAfter(c, 100, 2).solvent;
  REQUIRE(a.size() == b.size());
  CHECK(a.x == b.x);
  CHECK(a.y == b.y);
  CHECK(a.vx == b.vx);
  CHECK(a.vy == b.vy);
}
