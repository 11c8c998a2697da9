// Driving by body force, mean velocity or Peclet number, and k0 of k/k0.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>

#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"
#include "TestSupport.h"
#include "sim/CleanReference.h"
#include "sim/Observables.h"
#include "sim/State.h"
#include "solvent/SrdTheory.h"

using namespace clogsim;
using clogsim::test::smallConfig;

namespace {
constexpr double kNu90 = 0.680185;  // analytic nu at M = 5, dt = 0.1, alpha = 90 deg (docs/MODEL.md: 0.680)
}

TEST_CASE("A stated mean velocity gives the slit body force g = 12 nu v / W^2", "[driving]") {
  Config c = smallConfig(30, 40, XBoundary::Walls);
  applySetting(c, "flow.mean_velocity=0.05");
  const DrivingReport r = driving(c);
  CHECK(r.stated == Driving::MeanVelocity);
  CHECK(r.viscosity == Approx(kNu90).epsilon(1e-5));
  CHECK(bodyForce(c) == Approx(12.0 * kNu90 * 0.05 / 900.0).epsilon(1e-5));
  CHECK(r.maxVelocity == Approx(0.075));
  CHECK(r.reynolds == Approx(0.05 * 1.5 / kNu90).epsilon(1e-5));
  CHECK(r.mach == Approx(0.075 / std::sqrt(2.0)).epsilon(1e-9));
  CHECK(r.paperBodyForce == Approx(bodyForce(c) * 4.0 / 3.0).epsilon(1e-9));
  // A body force gives back the mean velocity of the slit.
  Config b = smallConfig(30, 40, XBoundary::Walls);
  char g[64];
  std::snprintf(g, sizeof g, "solvent.body_force=%.17g", bodyForce(c));
  applySetting(b, g);
  CHECK(driving(b).meanVelocity == Approx(0.05).epsilon(1e-5));
  CHECK(driving(b).stated == Driving::BodyForce);
}

TEST_CASE("A stated Peclet number gives v = Pe D / R", "[driving]") {
  Config c = smallConfig(75, 40, XBoundary::Walls);
  applySetting(c, "flow.colloid_diffusion=0.004");
  applySetting(c, "flow.peclet=10");
  validate(c);
  const DrivingReport r = driving(c);
  CHECK(r.stated == Driving::Peclet);
  CHECK(r.meanVelocity == Approx(10 * 0.004 / 1.5));
  CHECK(r.peclet == Approx(10.0));
  CHECK(bodyForce(c) == Approx(12.0 * kNu90 * r.meanVelocity / (75.0 * 75.0)).epsilon(1e-5));
  // Changing alpha afterwards re-derives g with the new viscosity.
  applySetting(c, "solvent.alpha_deg=130");
  CHECK(bodyForce(c) == Approx(12.0 * 1.153 * r.meanVelocity / (75.0 * 75.0)).epsilon(2e-3));
  // Un-stating the derived driving falls back to the stated body force (none here).
  applySetting(c, "flow.peclet=0");
  CHECK(bodyForce(c) == 0.0);
}

TEST_CASE("Two drivings, Peclet without D, a supersonic drive: clear errors", "[driving]") {
  Config c = smallConfig(30, 40, XBoundary::Walls);
  applySetting(c, "solvent.body_force=1e-4");
  applySetting(c, "flow.mean_velocity=0.05");
  CHECK_THROWS_WITH(validate(c), Catch::Contains("2 drivings at once") && Catch::Contains("solvent.body_force") &&
                                      Catch::Contains("flow.mean_velocity"));
  Config p = smallConfig(30, 40, XBoundary::Walls);
  applySetting(p, "flow.peclet=5");
  CHECK_THROWS_WITH(validate(p), Catch::Contains("flow.colloid_diffusion"));
  Config m = smallConfig(30, 40, XBoundary::Walls);
  applySetting(m, "flow.mean_velocity=1");  // v_max 1.5 > c_s = 1.41
  CHECK_THROWS_WITH(validate(m), Catch::Contains("Mach"));
  Config bulk = smallConfig(30, 40, XBoundary::Periodic);
  applySetting(bulk, "flow.mean_velocity=0.05");
  CHECK_THROWS_WITH(validate(bulk), Catch::Contains("need walls"));
}

TEST_CASE("The resolved config of a derived driving reads back to the same body force", "[driving]") {
  Config c = smallConfig(30, 40, XBoundary::Walls);
  applySetting(c, "flow.mean_velocity=0.05");
  Config back;
  loadConfigText(back, toToml(c), "resolved");
  CHECK_NOTHROW(validate(back));
  CHECK(bodyForce(back) == bodyForce(c));
  CHECK(toToml(back) == toToml(c));
  // A body force set directly in code (tests, benchmarks) is kept by toToml.
  Config d = smallConfig(30, 40, XBoundary::Walls);
  d.flow.bodyForce = 2e-4;
  Config dback;
  loadConfigText(dback, toToml(d), "direct");
  CHECK(bodyForce(dback) == 2e-4);
}

TEST_CASE("The Poiseuille start puts the solvent and the discs on the slit profile", "[driving]") {
  Config c = smallConfig(30, 40, XBoundary::Walls);
  applySetting(c, "flow.mean_velocity=0.1");
  applySetting(c, "flow.initial_profile=poiseuille");
  applySetting(c, "colloids.count=4");
  validate(c);
  const State s = makeInitialState(c);
  const FlowMoments f = measureFlow(s);
  // Thermal noise of the mean: sqrt(1/6000) = 0.013; the profile's mean over the particles is 0.1.
  CHECK(f.meanVy == Approx(0.1).margin(0.04));
  for (std::size_t i = 0; i < s.colloids.size(); ++i) {
    const double x = s.colloids.x[i];
    CHECK(s.colloids.vy[i] == Approx(bodyForce(c) * x * (30 - x) / (2 * kNu90)).epsilon(1e-6));
  }
}

TEST_CASE("k0 of a clean reference run matches the slit flow within its error", "[driving][physics]") {
  Config c = smallConfig(20, 40, XBoundary::Walls);
  applySetting(c, "flow.mean_velocity=0.1");
  applySetting(c, "flow.k0=reference");
  // 40 slowest-mode lifetimes (tau = 60 t0): error sqrt(1/4000) sqrt(2/40) = 0.0035.
  applySetting(c, "flow.k0_steps=24000");
  validate(c);
  const CleanFlow k0 = cleanChannelFlow(c, false);
  CHECK(std::string(k0.source) == "reference");
  CHECK(k0.error == Approx(std::sqrt(1.0 / 4000.0) * std::sqrt(2.0 * slowestModeLifetime(c) / 2400.0)));
  // The measured SRD viscosity is ~2 % above the analytic one (Poiseuille test), so the clean
  // flow is ~2 % below v; the reference run must find it within 3 of its standard errors.
  INFO("k0 = " << k0.k0 << " +- " << k0.error);
  CHECK(std::fabs(k0.k0 - 0.1 / 1.02) < 3.0 * k0.error);
  CHECK(k0.error < 0.005);
  applySetting(c, "flow.k0=given");
  applySetting(c, "flow.k0_value=0.2");
  CHECK(cleanChannelFlow(c, false).k0 == 0.2);
}
