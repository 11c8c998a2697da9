// The transmitted-light shadow of spheres (render/SphereShadow.h): Beer-Lambert
// along every chord in focus, and a defocus blur that keeps each sphere's
// integrated optical depth and adds its variance to the shadow's.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "SphereShadow.h"

using namespace clogsim::render;

namespace {

const ShadowGrid kGrid{400, 400, 0.0, 0.0, 8.0};  // 50 x 50 a0 at 8 pixels per a0

struct Moments {
  double total, meanX, meanY, varX, varY, peak;
};

// Integrated optical depth (a0^2), its centroid and per-axis variance (a0, a0^2), and the peak.
Moments moments(const std::vector<double>& tau, const ShadowGrid& g) {
  Moments m{0, 0, 0, 0, 0, 0};
  const double a = 1.0 / (g.pixelsPerA0 * g.pixelsPerA0);
  auto centre = [&](int i) { return (i + 0.5) / g.pixelsPerA0; };
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double t = tau[static_cast<std::size_t>(j) * g.nx + i];
      m.total += t * a;
      m.meanX += t * a * centre(i);
      m.meanY += t * a * centre(j);
      m.peak = std::max(m.peak, t);
    }
  m.meanX /= m.total;
  m.meanY /= m.total;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const double t = tau[static_cast<std::size_t>(j) * g.nx + i] * a;
      m.varX += t * (centre(i) - m.meanX) * (centre(i) - m.meanX);
      m.varY += t * (centre(j) - m.meanY) * (centre(j) - m.meanY);
    }
  m.varX /= m.total;
  m.varY /= m.total;
  return m;
}

}  // namespace

TEST_CASE("sphere shadow in focus: Beer-Lambert along each chord", "[render][shadow]") {
  const double R = 1.5, mu = 0.4;
  const ShadowSphere s{25.0, 25.0, 3.0, R, mu};
  DepthOfField dof;
  dof.focusZ = 3.0;
  const std::vector<double> tau = opticalDepth({s}, kGrid, dof);
  const std::vector<double> t = transmittance(tau);
  // Pixels (200, 200) and (207, 203): centres at (25.0625, 25.0625) and (25.9375, 25.4375).
  for (auto [i, j] : {std::pair{200, 200}, std::pair{207, 203}, std::pair{211, 200}, std::pair{220, 200}}) {
    const double dx = (i + 0.5) / 8.0 - 25.0, dy = (j + 0.5) / 8.0 - 25.0, b2 = dx * dx + dy * dy;
    const double chord = b2 < R * R ? 2.0 * std::sqrt(R * R - b2) : 0.0;
    INFO("pixel " << i << ", " << j);
    CHECK(tau[static_cast<std::size_t>(j) * kGrid.nx + i] == Approx(mu * chord).margin(1e-12));
    CHECK(t[static_cast<std::size_t>(j) * kGrid.nx + i] == Approx(std::exp(-mu * chord)).margin(1e-12));
  }
  const Moments m = moments(tau, kGrid);
  CHECK(m.total == Approx(mu * 4.0 / 3.0 * std::numbers::pi * R * R * R).epsilon(5e-3));
  CHECK(m.varX == Approx(R * R / 5.0).epsilon(1e-2));  // a ball's mass per axis: R^2 / 5
  CHECK(m.varY == Approx(R * R / 5.0).epsilon(1e-2));
  CHECK(m.peak <= 2.0 * mu * R);
}

TEST_CASE("sphere shadow out of focus: the same optical depth, spread by the depth of field", "[render][shadow]") {
  const double R = 1.5, mu = 0.4;
  DepthOfField dof;  // NA 0.25, focus at z = 0
  dof.sigma0 = 0.2;
  const Moments inFocus = moments(opticalDepth({{25.0, 25.0, 0.0, R, mu}}, kGrid, dof), kGrid);
  for (double dz : {5.0, 20.0}) {
    INFO("dz = " << dz);
    const double sigma = dof.sigma(dz);
    // sigma = sqrt(0.2^2 + (dz tan(asin 0.25) / 2)^2): tan(asin 0.25) = 0.2582.
    CHECK(sigma == Approx(std::hypot(0.2, dz * 0.258199 / 2.0)).epsilon(1e-5));
    const std::vector<double> tau = opticalDepth({{25.0, 25.0, dz, R, mu}}, kGrid, dof);
    const Moments m = moments(tau, kGrid);
    CHECK(m.total == Approx(inFocus.total).epsilon(1e-6));  // the kernels are normalised
    CHECK(m.meanX == Approx(25.0).epsilon(1e-9));
    CHECK(m.varX == Approx(R * R / 5.0 + sigma * sigma).epsilon(1e-2));
    CHECK(m.varY == Approx(R * R / 5.0 + sigma * sigma).epsilon(1e-2));
    CHECK(m.peak < inFocus.peak);
    // Above and below the focal plane alike.
    CHECK(opticalDepth({{25.0, 25.0, -dz, R, mu}}, kGrid, dof) == tau);
  }
}

TEST_CASE("sphere shadows add, and bad input is refused", "[render][shadow]") {
  const DepthOfField dof;
  const ShadowSphere a{20.0, 25.0, 0.0, 1.5, 0.4}, b{21.0, 25.5, 0.0, 1.5, 0.7};
  const std::vector<double> ta = opticalDepth({a}, kGrid, dof), tb = opticalDepth({b}, kGrid, dof),
                            tab = opticalDepth({a, b}, kGrid, dof);
  double worst = 0.0;
  for (std::size_t k = 0; k < tab.size(); ++k) worst = std::max(worst, std::fabs(tab[k] - ta[k] - tb[k]));
  CHECK(worst < 1e-12);
  // A sphere half outside the picture is cut, not wrapped or refused.
  const double inside = moments(opticalDepth({{0.0, 25.0, 0.0, 1.5, 0.4}}, kGrid, dof), kGrid).total;
  CHECK(inside == Approx(0.5 * 0.4 * 4.0 / 3.0 * std::numbers::pi * 3.375).epsilon(2e-2));
  CHECK_THROWS_WITH(opticalDepth({{1, 1, 0, 0.0, 0.4}}, kGrid, dof), Catch::Contains("radius"));
  CHECK_THROWS_WITH(opticalDepth({{1, 1, 0, 1.0, -1}}, kGrid, dof), Catch::Contains("optical depth"));
  CHECK_THROWS_WITH(opticalDepth({a}, ShadowGrid{0, 10, 0, 0, 8}, dof), Catch::Contains("at least one"));
  DepthOfField bad;
  bad.numericalAperture = 1.0;
  CHECK_THROWS_WITH(opticalDepth({a}, kGrid, bad), Catch::Contains("numerical aperture"));
}
