// The pieces of 3-D SRD that stand on their own: the uniform rotation axis,
// Rodrigues' rotation, one cell's collision, and the 3-D velocity memory of
// SrdTheory.h measured by colliding Poisson-occupied cells.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include "TestSupport.h"
#include "core/Random.h"
#include "solvent/Rotation3.h"
#include "solvent/SrdTheory.h"

using namespace clogsim;

namespace {

constexpr double kPi = std::numbers::pi;

// Axes from the collision's random stream, one per (step, cell).
std::vector<Vec3> axes(std::size_t count, Vec3 (*draw)(double, double)) {
  std::vector<Vec3> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    Rng rng(7, RngStream::Collision, i / 1000, static_cast<std::uint32_t>(i % 1000));
    const double u1 = rng.uniform(), u2 = rng.uniform();
    out.push_back(draw(u1, u2));
  }
  return out;
}

// p-values of the KS tests of z against U(-1, 1) and of the azimuth against U(-pi, pi).
std::pair<double, double> uniformityPValues(const std::vector<Vec3>& a) {
  std::vector<double> z, phi;
  for (const Vec3& n : a) {
    z.push_back(n.z);
    phi.push_back(std::atan2(n.y, n.x));
  }
  const double pz = test::ksPValue(z, [](double v) { return std::clamp(0.5 * (v + 1.0), 0.0, 1.0); });
  const double pphi = test::ksPValue(phi, [](double v) { return std::clamp((v + kPi) / (2.0 * kPi), 0.0, 1.0); });
  return {pz, pphi};
}

// A Poisson(mean) count by multiplying uniforms (Knuth; fine for small means).
int poisson(Rng& rng, double mean) {
  const double limit = std::exp(-mean);
  int k = 0;
  for (double prod = rng.uniformPositive(); prod > limit; prod *= rng.uniformPositive()) ++k;
  return k;
}

}  // namespace

TEST_CASE("3-D rotation axes are unit vectors uniform on the sphere", "[unit][srd3d]") {
  const std::vector<Vec3> a = axes(200000, uniformAxis);
  Vec3 mean{0, 0, 0};
  double worstNorm = 0.0;
  for (const Vec3& n : a) {
    worstNorm = std::max(worstNorm, std::fabs(std::sqrt(dot(n, n)) - 1.0));
    mean = {mean.x + n.x, mean.y + n.y, mean.z + n.z};
  }
  CHECK(worstNorm < 1e-15);
  // Each component of a uniform axis has variance 1/3: the mean of 2e5 lies within 5 sigma of 0.
  const double sigma = std::sqrt(1.0 / 3.0 / static_cast<double>(a.size()));
  CHECK(std::fabs(mean.x / static_cast<double>(a.size())) < 5 * sigma);
  CHECK(std::fabs(mean.y / static_cast<double>(a.size())) < 5 * sigma);
  CHECK(std::fabs(mean.z / static_cast<double>(a.size())) < 5 * sigma);
  const auto [pz, pphi] = uniformityPValues(a);
  CHECK(pz > 0.01);
  CHECK(pphi > 0.01);
  // The test can fail: axes with a uniform polar angle crowd the poles.
  const auto polar = [](double u1, double u2) {
    const double theta = kPi * u1, phi = 2.0 * kPi * u2;
    return Vec3{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
  };
  CHECK(uniformityPValues(axes(200000, polar)).first < 1e-6);
}

TEST_CASE("turnCosSin: cos and sin of 2 pi t within 2 ulp of the long-double values, on every quarter", "[unit][srd3d]") {
  double worst = 0.0;
  auto check = [&](double t) {
    double c, s;
    turnCosSin(t, c, s);
    const long double a = 2.0L * 3.141592653589793238462643383279502884L * static_cast<long double>(t);
    worst = std::max({worst, static_cast<double>(std::fabs(c - std::cos(a))),
                      static_cast<double>(std::fabs(s - std::sin(a)))});
  };
  for (int k = 0; k <= 200000; ++k) check(k / 200000.0);
  for (int q = 0; q <= 8; ++q)  // around the quarter and eighth turns, where the reduction switches
    for (int d = -50; d <= 50; ++d) check(std::max(0.0, std::min(1.0, q / 8.0 + d * 1e-17 * (1 << 20))));
  CHECK(worst < 2.3e-16);  // 2 ulp of 1
  double c, s;
  turnCosSin(0.25, c, s);
  CHECK(std::fabs(c) < 1e-16);
  CHECK(s == 1.0);
}

TEST_CASE("Rodrigues' rotation turns the part normal to the axis by alpha and keeps the rest", "[unit][srd3d]") {
  const Vec3 n = uniformAxis(0.31, 0.77);
  const Vec3 w{0.4, -1.3, 2.2};
  for (double alphaDeg : {90.0, 130.0, -130.0}) {
    const double a = alphaDeg * kPi / 180.0, c = std::cos(a), s = std::sin(a);
    const Vec3 r = rotateAbout(n, c, s, w);
    CHECK(std::fabs(dot(r, r) - dot(w, w)) < 1e-12);  // length
    CHECK(std::fabs(dot(n, r) - dot(n, w)) < 1e-12);  // component along the axis
    // The normal parts: angle alpha, turned counter-clockwise about n for alpha > 0.
    const double along = dot(n, w);
    const Vec3 wp{w.x - along * n.x, w.y - along * n.y, w.z - along * n.z};
    const Vec3 rp{r.x - along * n.x, r.y - along * n.y, r.z - along * n.z};
    CHECK(dot(wp, rp) / dot(wp, wp) == Approx(c).margin(1e-12));
    CHECK(dot(n, cross(wp, rp)) / dot(wp, wp) == Approx(s).margin(1e-12));
    const Vec3 back = rotateAbout(n, c, -s, r);  // R(-alpha) R(alpha) = 1
    CHECK(std::fabs(back.x - w.x) + std::fabs(back.y - w.y) + std::fabs(back.z - w.z) < 1e-12);
  }
}

TEST_CASE("one 3-D cell's collision conserves momentum and energy to 1e-12", "[unit][srd3d]") {
  std::vector<double> vx{1.3, -0.4, 0.25, 2.0, -1.1, 0.6}, vy{-0.7, 0.9, 1.6, -0.2, 0.3, -1.4},
      vz{0.5, -2.1, 0.05, 0.8, 1.2, -0.3};
  const auto totals = [&] {
    double px = 0, py = 0, pz = 0, e = 0;
    for (std::size_t i = 0; i < vx.size(); ++i) {
      px += vx[i];
      py += vy[i];
      pz += vz[i];
      e += 0.5 * (vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i]);
    }
    return std::vector<double>{px, py, pz, e};
  };
  const std::vector<double> before = totals();
  const double a = 130.0 * kPi / 180.0;
  collideCell3(vx.data(), vy.data(), vz.data(), vx.size(), uniformAxis(0.12, 0.9), std::cos(a), std::sin(a));
  const std::vector<double> after = totals();
  for (int k = 0; k < 3; ++k) CHECK(std::fabs(after[k] - before[k]) < 1e-12);
  CHECK(std::fabs(after[3] - before[3]) < 1e-12 * before[3]);
  // A thermostat factor scales the relative kinetic energy by its square, momentum untouched.
  const double eRel = after[3] - 0.5 * (after[0] * after[0] + after[1] * after[1] + after[2] * after[2]) / 6.0;
  collideCell3(vx.data(), vy.data(), vz.data(), vx.size(), uniformAxis(0.5, 0.25), std::cos(a), std::sin(a), 1.1);
  const std::vector<double> scaled = totals();
  for (int k = 0; k < 3; ++k) CHECK(std::fabs(scaled[k] - before[k]) < 1e-12);
  const double eRel2 = scaled[3] - 0.5 * (scaled[0] * scaled[0] + scaled[1] * scaled[1] + scaled[2] * scaled[2]) / 6.0;
  CHECK(eRel2 == Approx(1.21 * eRel).epsilon(1e-12));
}

TEST_CASE("3-D collisions of Poisson-occupied cells keep the velocity memory of SrdTheory", "[physics][srd3d]") {
  // A tagged particle's cell holds it and Poisson(M) others (an ideal gas);
  // velocities Gaussian with kT/m = 1. gamma = sum v'.v / sum v^2 over many
  // cells must match velocityMemory3d (the 2-D formula would be far off).
  const double M = 5.0;
  for (double alphaDeg : {90.0, 130.0}) {
    const double a = alphaDeg * kPi / 180.0;
    double vv = 0.0, v2 = 0.0;
    std::vector<double> vx, vy, vz;
    for (std::uint32_t cell = 0; cell < 300000; ++cell) {
      Rng rng(11, RngStream::Collision, static_cast<std::uint64_t>(alphaDeg), cell);
      const std::size_t count = 1 + static_cast<std::size_t>(poisson(rng, M));
      vx.resize(count);
      vy.resize(count);
      vz.resize(count);
      for (std::size_t i = 0; i < count; ++i) {
        vx[i] = rng.normal();
        vy[i] = rng.normal();
        vz[i] = rng.normal();
      }
      const Vec3 v0{vx[0], vy[0], vz[0]};
      const double u1 = rng.uniform(), u2 = rng.uniform();
      const double sign = (rng.u32() & 1u) ? 1.0 : -1.0;
      collideCell3(vx.data(), vy.data(), vz.data(), count, uniformAxis(u1, u2), std::cos(a), sign * std::sin(a));
      vv += dot(v0, Vec3{vx[0], vy[0], vz[0]});
      v2 += dot(v0, v0);
    }
    const double gamma = vv / v2;
    INFO("alpha " << alphaDeg << ": measured gamma " << gamma << ", theory " << srd_theory::velocityMemory3d(M, a));
    CHECK(gamma == Approx(srd_theory::velocityMemory3d(M, a)).margin(0.006));
    CHECK(std::fabs(gamma - srd_theory::velocityMemory(M, a)) > 0.05);  // not the 2-D memory
    // D from the memory is the closed form of selfDiffusion3d.
    const double dt = 0.1, fromGamma = dt * (1.0 / (1.0 - srd_theory::velocityMemory3d(M, a)) - 0.5);
    CHECK(fromGamma == Approx(srd_theory::selfDiffusion3d(M, 1.0, 1.0, dt, a)).epsilon(1e-12));
  }
}
