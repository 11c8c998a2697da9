// The 3-D SRD solvent of the slot (solvent/Srd3d.h, geometry/Slot.h) against
// conservation laws, the Maxwell-Boltzmann distribution and the analytic
// transport coefficients of 3-D SRD (SrdTheory.h) and the duct (DuctFlow.h).
#include <omp.h>

#include <catch2/catch.hpp>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "TestSupport.h"
#include "core/Random.h"
#include "core/Units.h"
#include "geometry/DuctFlow.h"
#include "geometry/Slot.h"
#include "solvent/Srd3d.h"
#include "solvent/SrdTheory.h"

using namespace clogsim;

namespace {

SolventParams params3(double M, double alphaDeg, Thermostat th) {
  SolventParams p;
  p.density = M;
  p.alphaDeg = alphaDeg;
  p.thermostat = th;
  return p;
}

std::array<double, 3> momentum(const SolventParticles3& p) {
  std::array<double, 3> m{0, 0, 0};
  for (std::size_t i = 0; i < p.size(); ++i) {
    m[0] += p.vx[i];
    m[1] += p.vy[i];
    m[2] += p.vz[i];
  }
  return m;
}

double kinetic(const SolventParticles3& p) {
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) e += 0.5 * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i] + p.vz[i] * p.vz[i]);
  return e;
}

// Least-squares fit v = c0 + c1 s + c2 s^2 to strip means.
struct Fit {
  double c0, c1, c2;
  double at(double s) const { return c0 + (c1 + c2 * s) * s; }
};
Fit fitParabola(const std::vector<double>& s, const std::vector<double>& v) {
  double a[3][4] = {};
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double b[3] = {1.0, s[i], s[i] * s[i]};
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) a[r][c] += b[r] * b[c];
      a[r][3] += b[r] * v[i];
    }
  }
  for (int k = 0; k < 3; ++k)  // Gauss-Jordan on the 3 x 3 normal equations
    for (int r = 0; r < 3; ++r) {
      if (r == k) continue;
      const double f = a[r][k] / a[k][k];
      for (int c = k; c < 4; ++c) a[r][c] -= f * a[k][c];
    }
  return {a[0][3] / a[0][0], a[1][3] / a[1][1], a[2][3] / a[2][2]};
}

}  // namespace

TEST_CASE("3-D slot streaming: bounce-back at x and z walls is reversible and stays inside", "[unit][srd3d]") {
  const Slot slot({6, 8, 4, true, true});
  Rng rng(3, RngStream::InitVelocity, 0, 0);
  int reflected = 0;
  for (int i = 0; i < 2000; ++i) {
    const double x0 = 6 * rng.uniform(), y0 = 8 * rng.uniform(), z0 = 4 * rng.uniform();
    const double vx0 = 6 * rng.normal(), vy0 = 6 * rng.normal(), vz0 = 6 * rng.normal();
    double x = x0, y = y0, z = z0, vx = vx0, vy = vy0, vz = vz0;
    slot.stream(x, y, z, vx, vy, vz, 0.5, 0.0);
    REQUIRE(x >= 0.0);
    REQUIRE(x <= 6.0);
    REQUIRE(z >= 0.0);
    REQUIRE(z <= 4.0);
    if (vx * vx0 < 0.0) ++reflected;
    // Every speed is kept; reversed, the particle retraces its path.
    CHECK(vx * vx + vy * vy + vz * vz == Approx(vx0 * vx0 + vy0 * vy0 + vz0 * vz0).epsilon(1e-12));
    vx = -vx, vy = -vy, vz = -vz;
    slot.stream(x, y, z, vx, vy, vz, 0.5, 0.0);
    CHECK(std::fabs(x - x0) < 1e-9);
    CHECK(std::fabs(Box::minimumImage(y - y0, 8.0)) < 1e-9);
    CHECK(std::fabs(z - z0) < 1e-9);
  }
  CHECK(reflected > 500);  // the walls were really hit
  // Straight into the corner (x = 0, z = 0): every component comes back reversed.
  double x = 0.5, y = 1.0, z = 0.5, vx = -1.0, vy = 0.25, vz = -1.0;
  slot.stream(x, y, z, vx, vy, vz, 1.0, 0.0);
  CHECK(x == Approx(0.5));
  CHECK(z == Approx(0.5));
  CHECK(y == Approx(1.0));
  CHECK(vx == 1.0);
  CHECK(vy == -0.25);
  CHECK(vz == 1.0);
}

TEST_CASE("3-D periodic box without thermostat conserves momentum and energy over 1000 steps", "[physics][srd3d]") {
  Srd3dSolvent srd({10, 10, 10, false, false}, params3(5.0, 130.0, Thermostat::None), 0.0, 11);
  SolventParticles3& p = srd.particles();
  for (std::size_t i = 0; i < p.size(); ++i) p.vy[i] += 0.2;  // a net flow, so the momentum is not zero
  const auto m0 = momentum(p);
  const double e0 = kinetic(p);
  srd.advance(1000);
  const auto m1 = momentum(p);
  const double norm = std::hypot(m0[0], m0[1], m0[2]);
  CHECK(std::hypot(m1[0] - m0[0], m1[1] - m0[1], m1[2] - m0[2]) / norm < 1e-10);
  CHECK(std::fabs(kinetic(p) - e0) / e0 < 1e-10);
}

TEST_CASE("3-D SRD from equal speeds relaxes to Maxwell-Boltzmann in every component", "[physics][srd3d]") {
  for (Thermostat th : {Thermostat::None, Thermostat::MaxwellBoltzmannScaling}) {
    SolventParams sp = params3(5.0, 130.0, th);
    sp.initialVelocities = InitialVelocities::EqualSpeed;
    Srd3dSolvent srd({20, 20, 20, false, false}, sp, 0.0, 5);
    const SolventParticles3& p = srd.particles();
    CHECK(test::ksNormalPValue(p.vx, 1.0) < 1e-6);  // uniform on [-sqrt 3, sqrt 3]: must be rejected
    srd.advance(200);
    INFO("thermostat " << (th == Thermostat::None ? "none" : "mbs"));
    CHECK(test::ksNormalPValue(p.vx, 1.0) > 0.01);
    CHECK(test::ksNormalPValue(p.vy, 1.0) > 0.01);
    CHECK(test::ksNormalPValue(p.vz, 1.0) > 0.01);
    const double v2 = 2.0 * kinetic(p) / static_cast<double>(p.size());
    CHECK(std::fabs(v2 / 3.0 - 1.0) < 0.01);
  }
}

TEST_CASE("3-D SRD gives the same bits on 1 and 2 threads", "[unit][srd3d]") {
  const SlotBox box{8, 12, 6, true, true};
  SolventParams sp = params3(5.0, 130.0, Thermostat::MaxwellBoltzmannScaling);
  sp.sortInterval = 7;
  const int threads = omp_get_max_threads();
  std::vector<SolventParticles3> out;
  for (int t : {1, 2}) {
    omp_set_num_threads(t);
    Srd3dSolvent srd(box, sp, 0.01, 9);
    srd.advance(60);
    out.push_back(srd.particles());
  }
  omp_set_num_threads(threads);
  CHECK(out[0].x == out[1].x);
  CHECK(out[0].z == out[1].z);
  CHECK(out[0].vy == out[1].vy);
  CHECK(out[0].vz == out[1].vz);
}

namespace {

// Steady flow of a slot from rest under a body force that gives the clean
// slot the centre-line velocity `centre`: `relax` steps, then `samples`
// profiles 5 steps apart, binned in unit strips across x (walls in x) or in
// unit cells of the (x, z) section. Returns the mean v_y per bin.
std::vector<double> steadyProfile(Srd3dSolvent& srd, int relax, int samples, bool section) {
  const Slot& s = srd.slot();
  const int nx = static_cast<int>(s.lx()), nz = static_cast<int>(s.lz());
  const std::size_t bins = section ? static_cast<std::size_t>(nx * nz) : static_cast<std::size_t>(nx);
  std::vector<double> sum(bins, 0.0), count(bins, 0.0);
  srd.advance(relax);
  const SolventParticles3& p = srd.particles();
  for (int k = 0; k < samples; ++k) {
    srd.advance(5);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const int ix = std::min(nx - 1, static_cast<int>(p.x[i]));
      const int iz = std::min(nz - 1, static_cast<int>(p.z[i]));
      const std::size_t b = section ? static_cast<std::size_t>(iz * nx + ix) : static_cast<std::size_t>(ix);
      sum[b] += p.vy[i];
      count[b] += 1.0;
    }
  }
  for (std::size_t b = 0; b < bins; ++b) sum[b] /= count[b];
  return sum;
}

}  // namespace

TEST_CASE("3-D plane Poiseuille flow: viscosity within 3 % of the analytic nu at two angles, slip below 2 %",
          "[physics][srd3d]") {
  // Walls in x only (W = 16), periodic in y and z: the slit of 3-D SRD. M = 10.
  const int W = 16;
  for (double alpha : {90.0, 130.0}) {
    const double nu = srd_theory::kinematicViscosity3d(10.0, 1.0, 1.0, 0.1, units::degToRad(alpha));
    const double g = 8.0 * nu * 0.3 / (W * W);  // centre line 0.3 a0/t0
    Srd3dSolvent srd({W, 40, 8, true, false}, params3(10.0, alpha, Thermostat::MaxwellBoltzmannScaling), g, 21);
    const int tau = static_cast<int>(W * W / (std::numbers::pi * std::numbers::pi * nu) / 0.1);
    const std::vector<double> v = steadyProfile(srd, 6 * tau, 1500, false);
    std::vector<double> xs;
    for (int i = 0; i < W; ++i) xs.push_back(i + 0.5);
    const Fit f = fitParabola(xs, v);
    const double fitted = -g / (2.0 * f.c2), centre = f.at(0.5 * W);
    WARN("3-D Poiseuille W = " << W << ", alpha " << alpha << ": nu fitted " << fitted << ", analytic " << nu << " ("
                               << 100 * (fitted / nu - 1) << " %); slip " << f.at(0) / centre << " / "
                               << f.at(W) / centre << "; kT " << 2.0 * kinetic(srd.particles()) / 3.0 / static_cast<double>(srd.particles().size()));
    CHECK(std::fabs(fitted / nu - 1.0) < 0.03);
    CHECK(std::fabs(f.at(0) / centre) < 0.02);
    CHECK(std::fabs(f.at(W) / centre) < 0.02);
  }
}

TEST_CASE("3-D duct flow: mean velocity within 3 % of the series solution with the analytic nu", "[physics][srd3d]") {
  // Walls in x and z (24 x 16 section), the slot's geometry; alpha 90, M = 10.
  // The deviation is a wall effect and shrinks with the section: measured
  // (2026-12-21, clogsim run, mean of the second half) -2.8 % at 16 x 12 (four
  // seeds, 12,000 steps), -2.0 and -2.5 % at 24 x 16 (two seeds); a plane slit
  // of the same fluid is within 1 %. The mirror wall fill slightly over-corrects
  // the slip in 3-D (a slip length near -0.04 a0); the rest fill under-corrects
  // it (+7.5 % at 16 x 12). Driven to 0.3 a0/t0 so that the thermal noise of
  // the mean (sqrt(kT / m N) per sample) stays near 0.5 %.
  const int lx = 24, lz = 16;
  const double nu = srd_theory::kinematicViscosity3d(10.0, 1.0, 1.0, 0.1, units::degToRad(90.0));
  const Slot clean({lx, 24, lz, true, true});
  const double g = duct_flow::bodyForceFor(0.3, lx, lz, nu);
  Srd3dSolvent srd(clean.box(), params3(10.0, 90.0, Thermostat::MaxwellBoltzmannScaling), g, 31);
  const int tau = static_cast<int>(lz * lz / (std::numbers::pi * std::numbers::pi * nu) / 0.1);
  const std::vector<double> v = steadyProfile(srd, 6 * tau, 1200, true);
  double mean = 0.0;
  for (double u : v) mean += u / static_cast<double>(v.size());
  const double centre = 0.25 * (v[(lz / 2) * lx + lx / 2] + v[(lz / 2 - 1) * lx + lx / 2] + v[(lz / 2) * lx + lx / 2 - 1] +
                                v[(lz / 2 - 1) * lx + lx / 2 - 1]);
  const double expectCentre = clean.cleanVelocity(0.5 * lx, 0.5 * lz, g, nu);
  WARN("3-D duct " << lx << " x " << lz << ": mean " << mean << " (series " << clean.cleanMeanVelocity(g, nu) << ", "
                   << 100 * (mean / clean.cleanMeanVelocity(g, nu) - 1) << " %), centre " << centre << " (series "
                   << expectCentre << ")");
  CHECK(mean == Approx(clean.cleanMeanVelocity(g, nu)).epsilon(0.03));
  CHECK(centre == Approx(expectCentre).epsilon(0.05));
  // The duct is not a slit: its mean is well below the slit's g lz^2 / (12 nu) of the shorter side.
  CHECK(mean < 0.75 * g * lz * lz / (12.0 * nu));
}

TEST_CASE("3-D self-diffusion at lambda = 1 within 5 % of the molecular-chaos D", "[physics][srd3d]") {
  // dt = 1 (lambda = a0), M = 10, alpha 90, periodic 10^3, no thermostat.
  SolventParams sp = params3(10.0, 90.0, Thermostat::None);
  sp.dt = 1.0;
  sp.sortInterval = 0;  // the particles keep their places in the arrays
  const SlotBox box{10, 10, 10, false, false};
  Srd3dSolvent srd(box, sp, 0.0, 41);
  const SolventParticles3& p = srd.particles();
  const std::size_t n = p.size();
  std::vector<double> d(3 * n, 0.0), prev[3] = {p.x, p.y, p.z};
  auto msd = [&] {
    const std::vector<double>* now[3] = {&p.x, &p.y, &p.z};
    double m = 0.0;
    for (int a = 0; a < 3; ++a)
      for (std::size_t i = 0; i < n; ++i) {
        d[3 * i + a] += Box::minimumImage((*now[a])[i] - prev[a][i], 10.0);
        prev[a][i] = (*now[a])[i];
        m += d[3 * i + a] * d[3 * i + a];
      }
    return m / static_cast<double>(n);
  };
  double m20 = 0.0, m100 = 0.0;
  for (int s = 1; s <= 100; ++s) {
    srd.step();
    const double m = msd();
    if (s == 20) m20 = m;
    if (s == 100) m100 = m;
  }
  const double D = (m100 - m20) / (6.0 * 80.0 * sp.dt);
  const double theory = srd_theory::selfDiffusion3d(10.0, 1.0, 1.0, 1.0, units::degToRad(90.0));
  WARN("3-D self-diffusion, lambda = 1: D " << D << ", molecular chaos " << theory << " (" << 100 * (D / theory - 1)
                                            << " %)");
  CHECK(D == Approx(theory).epsilon(0.05));
}

