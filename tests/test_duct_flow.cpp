// The clean rectangular duct (geometry/DuctFlow.h) against published numbers
// and against its own differential equation.
#include <catch2/catch.hpp>

#include <cmath>

#include "geometry/DuctFlow.h"

using namespace clogsim;

namespace {
// Fanning friction factor times Reynolds number on the hydraulic diameter
// D_h = 4 A / P: tau_w = rho g D_h / 4 (force balance), f = tau_w / (rho u^2 / 2),
// Re = u D_h / nu, so f Re = g D_h^2 / (2 nu u).
double fanningFRe(double lx, double lz) {
  const double dh = 4.0 * lx * lz / (2.0 * (lx + lz));
  return dh * dh / (2.0 * duct_flow::meanVelocity(lx, lz, 1.0, 1.0));
}
}  // namespace

TEST_CASE("duct flow: friction factors of Shah and London's table", "[unit][duct]") {
  // Shah & London (1978), laminar flow in rectangular ducts, f Re by aspect ratio.
  CHECK(fanningFRe(1.0, 1.0) == Approx(14.227).epsilon(1e-4));
  CHECK(fanningFRe(0.5, 1.0) == Approx(15.548).epsilon(1e-4));
  CHECK(fanningFRe(1.0, 0.25) == Approx(18.233).epsilon(1e-4));
  CHECK(fanningFRe(0.125, 1.0) == Approx(20.585).epsilon(1e-4));
  CHECK(fanningFRe(10.0, 1.0) == Approx(21.169).epsilon(1e-4));  // the experiment's slot, 500 x 50 um
  // and the square duct's centre velocity, 2.0962 times the mean.
  CHECK(duct_flow::peakToMean(1.0, 1.0) == Approx(2.0962).epsilon(1e-4));
}

TEST_CASE("duct flow: a wide duct tends to the slit", "[unit][duct]") {
  // The mean tends to the slit's g a^2 / (12 nu), less the end walls' share ~ a / b.
  for (double b : {10.0, 100.0, 1000.0}) {
    const double deficit = 1.0 - duct_flow::meanVelocity(1.0, b, 1.0, 1.0) * 12.0;
    CHECK(deficit > 0.0);
    CHECK(deficit < 1.0 / b);
  }
  // Far from the end walls the profile is the slit's parabola g x (a - x) / (2 nu).
  CHECK(duct_flow::velocity(0.3, 50.0, 1.0, 100.0, 2.0, 0.5) == Approx(2.0 * 0.3 * 0.7 / 1.0).epsilon(1e-12));
  CHECK(duct_flow::peakToMean(1.0, 1000.0) == Approx(1.5).epsilon(2e-3));
}

TEST_CASE("duct flow: the profile solves the Poisson problem and averages to the mean", "[unit][duct]") {
  const double lx = 25.0, lz = 12.0, g = 0.002, nu = 0.7;
  // Zero on the walls, symmetric, and the same with the sides swapped.
  CHECK(duct_flow::velocity(0.0, 6.0, lx, lz, g, nu) == 0.0);
  CHECK(std::fabs(duct_flow::velocity(1e-9, 6.0, lx, lz, g, nu)) < 1e-9);
  CHECK(std::fabs(duct_flow::velocity(12.5, 1e-9, lx, lz, g, nu)) < 1e-9);
  CHECK(duct_flow::velocity(3.0, 2.0, lx, lz, g, nu) == Approx(duct_flow::velocity(22.0, 10.0, lx, lz, g, nu)).epsilon(1e-12));
  CHECK(duct_flow::velocity(3.0, 2.0, lx, lz, g, nu) == Approx(duct_flow::velocity(2.0, 3.0, lz, lx, g, nu)).epsilon(1e-12));
  // The Laplacian by central differences is -g / nu at interior points.
  const double h = 1e-2;
  for (auto [x, z] : {std::pair{12.5, 6.0}, std::pair{2.0, 1.5}, std::pair{20.0, 10.5}, std::pair{0.7, 11.2}}) {
    const auto u = [&](double a, double b) { return duct_flow::velocity(a, b, lx, lz, g, nu); };
    const double lap = (u(x + h, z) + u(x - h, z) + u(x, z + h) + u(x, z - h) - 4.0 * u(x, z)) / (h * h);
    INFO("at (" << x << ", " << z << ")");
    CHECK(lap == Approx(-g / nu).epsilon(1e-4));
  }
  // The midpoint rule over the section gives the closed-form mean (second order in the grid).
  const int nx = 200, nz = 100;
  double sum = 0.0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nz; ++j) sum += duct_flow::velocity((i + 0.5) * lx / nx, (j + 0.5) * lz / nz, lx, lz, g, nu);
  CHECK(sum / (nx * nz) == Approx(duct_flow::meanVelocity(lx, lz, g, nu)).epsilon(2e-4));
  CHECK(duct_flow::bodyForceFor(duct_flow::meanVelocity(lx, lz, g, nu), lx, lz, nu) == Approx(g).epsilon(1e-12));
}
