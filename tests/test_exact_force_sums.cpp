// The order-free sums of core/ExactSum.h, and the colloid MD built on them:
// the force and correction sums on a disc or sphere do not depend on the
// order of the near solvent, which is what lets MPI ranks each integrate
// their own near particles and add the colloids' sums (tests/mpi/ check the
// ranks themselves); and core/ParallelErrors.h, which carries an error out
// of the threaded MD loops.
#include <omp.h>

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "TestSupport.h"
#include "colloids/ColloidDynamics.h"
#include "colloids/SphereDynamics.h"
#include "core/ExactSum.h"
#include "core/ParallelErrors.h"
#include "io/ConfigValidation.h"
#include "sim/SlotSystem.h"
#include "sim/State.h"

using namespace clogsim;

namespace {

struct Pair {
  std::int64_t w[2] = {0, 0};
  void add(double t) { exact::add(w, t); }
  double value() const { return exact::value(w); }
};

// Terms of every size a force sum meets: 1e-9 to 1e6, both signs.
std::vector<double> mixedTerms(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> exponent(-9.0, 6.0), unit(-1.0, 1.0);
  std::vector<double> t(n);
  for (double& v : t) v = unit(rng) * std::pow(10.0, exponent(rng));
  return t;
}

}  // namespace

TEST_CASE("Exact sums: any order and any split of the terms give the same bits, within 2^-53 per term",
          "[unit][exact]") {
  const std::vector<double> t = mixedTerms(5000, 3);
  Pair forward, backward, split[3];
  for (const double v : t) forward.add(v);
  for (auto it = t.rbegin(); it != t.rend(); ++it) backward.add(*it);
  std::vector<double> shuffled = t;
  std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(11));
  for (std::size_t i = 0; i < shuffled.size(); ++i) split[i % 3].add(shuffled[i]);
  Pair joined;  // three partial sums added as integers, as MPI_Allreduce does
  for (const Pair& p : split)
    for (int k = 0; k < 2; ++k) joined.w[k] += p.w[k];
  CHECK(forward.w[0] == backward.w[0]);
  CHECK(forward.w[1] == backward.w[1]);
  CHECK(forward.w[0] == joined.w[0]);
  CHECK(forward.w[1] == joined.w[1]);
  CHECK(forward.value() == joined.value());

  // Against a sum in long double (64-bit mantissa) and compensation.
  long double ref = 0.0L, c = 0.0L;
  for (const double v : t) {
    const long double y = static_cast<long double>(v) - c, s = ref + y;
    c = (s - ref) - y;
    ref = s;
  }
  const double bound = static_cast<double>(t.size()) * std::ldexp(1.0, -53) + std::ldexp(1.0, -40);
  INFO("exact " << forward.value() << ", reference " << static_cast<double>(ref));
  CHECK(std::fabs(forward.value() - static_cast<double>(ref)) < bound);

  // Doubles added in other orders round otherwise: what the pairs are for.
  std::vector<double> orders;
  std::vector<double> u = t;
  std::mt19937_64 rng(5);
  for (int k = 0; k < 10; ++k) {
    std::shuffle(u.begin(), u.end(), rng);
    double f = 0.0;
    for (const double v : u) f += v;
    orders.push_back(f);
  }
  std::sort(orders.begin(), orders.end());
  CHECK(orders.front() != orders.back());
}

TEST_CASE("Exact sums: small terms keep their digits, and the range is refused beyond 2^30", "[unit][exact]") {
  Pair p;
  p.add(1.0e5);
  p.add(3.0e-12);
  p.add(-1.0e5);
  CHECK(p.value() == Approx(3.0e-12).epsilon(1e-4));  // the remainder word keeps it
  CHECK(exact::inRange(1.0e9));
  CHECK_FALSE(exact::inRange(std::ldexp(1.0, 30)));
  CHECK_FALSE(exact::inRange(-2.0e9));
  CHECK_FALSE(exact::inRange(std::numeric_limits<double>::quiet_NaN()));
  Pair negative;
  negative.add(-2.5);
  negative.add(-0.125);
  CHECK(negative.value() == -2.625);
}

namespace {

// A 2-D wall system with discs and its near solvent; `reversed`: the MD
// gets the near particles in the opposite order. Returns the discs after
// `intervals` collision intervals of MD alone (no SRD step between).
Colloids discsAfter(bool exactSums, bool reversed, int intervals) {
  Config c = test::smallConfig(24, 40, XBoundary::Walls);
  c.colloids.count = 8;
  c.colloids.epsCC = 20.0;
  c.flow.bodyForce = 0.002;
  c.solvent.exactSums = exactSums;
  validate(c);
  State s = makeInitialState(c);
  const Channel channel(c.box);
  ColloidDynamics md(channel, c.solvent, c.colloids, bodyForce(c));
  SolventParticles& p = s.solvent;
  std::vector<std::uint8_t> flags(p.size());
  for (int t = 0; t < intervals; ++t) {
    md.beginInterval(s.colloids);
    md.markNear(p.x.data(), p.y.data(), p.vx.data(), p.vy.data(), p.size(), flags.data());
    std::vector<std::uint32_t> near;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (flags[i]) near.push_back(static_cast<std::uint32_t>(i));
    REQUIRE(near.size() > 50);
    if (reversed) std::reverse(near.begin(), near.end());
    md.integrate(s.colloids, p, near, static_cast<std::int64_t>(t) * c.colloids.mdSteps);
    for (std::size_t i = 0; i < p.size(); ++i)  // the others stream freely (no collisions: not needed here)
      if (!flags[i]) channel.stream(p.x[i], p.y[i], p.vx[i], p.vy[i], c.solvent.dt, bodyForce(c));
  }
  return s.colloids;
}

}  // namespace

TEST_CASE("2-D colloid MD with exact sums: the discs do not depend on the order of the near solvent",
          "[colloids][md][exact]") {
  const Colloids a = discsAfter(true, false, 30), b = discsAfter(true, true, 30);
  CHECK(a.x == b.x);
  CHECK(a.y == b.y);
  CHECK(a.vx == b.vx);
  CHECK(a.vy == b.vy);
  // Floating sums (one process's default) round in the order of the particles.
  const Colloids f = discsAfter(false, false, 30), g = discsAfter(false, true, 30);
  CHECK(f.vx != g.vx);
  // And the two kinds of sum are the same physics to rounding.
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::fabs(a.x[i] - f.x[i]));
  INFO("largest |x_exact - x_floating| after 30 intervals: " << worst);
  CHECK(worst < 1e-9);
}

TEST_CASE("3-D sphere MD: the spheres do not depend on the order of the near solvent", "[spheres3d][exact]") {
  SolventParams solvent;
  solvent.density = 5.0;
  ColloidParams colloids;
  colloids.count = 6;
  colloids.diameter = 3.0;
  colloids.epsCC = 20.0;
  const SlotSystem sys({12, 16, 10, true, true}, solvent, colloids, 0.002, 7);
  auto after = [&](bool reversed) {
    Spheres s = sys.spheres();
    SolventParticles3 p = sys.solvent().particles();
    const Slot& slot = sys.solvent().slot();
    SphereDynamics md(slot, solvent, colloids, 0.002);
    std::vector<std::uint8_t> flags;
    std::vector<std::uint32_t> near;
    for (int t = 0; t < 30; ++t) {
      md.beginInterval(s);
      md.collectNear(p, flags, near);
      REQUIRE(near.size() > 50);
      if (reversed) std::reverse(near.begin(), near.end());
      md.integrate(s, p, near, static_cast<std::int64_t>(t) * colloids.mdSteps);
      for (std::size_t i = 0; i < p.size(); ++i)  // the others stream freely
        if (!flags[i]) slot.stream(p.x[i], p.y[i], p.z[i], p.vx[i], p.vy[i], p.vz[i], solvent.dt, 0.002);
    }
    return s;
  };
  const Spheres a = after(false), b = after(true);
  CHECK(a.x == b.x);
  CHECK(a.z == b.z);
  CHECK(a.vx == b.vx);
  CHECK(a.vz == b.vz);
}

TEST_CASE("ParallelErrors: an error inside a threaded loop is rethrown after it, the lowest index's",
          "[unit][threads]") {
  for (const int threads : {1, 2}) {
    ParallelErrors errors;
    int ran = 0;
#pragma omp parallel for schedule(static) num_threads(threads) reduction(+ : ran)
    for (std::ptrdiff_t i = 0; i < 1000; ++i)
      errors.run(i, [&] {
        ++ran;
        if (i == 700 || i == 300) throw std::runtime_error("particle " + std::to_string(i));
      });
    CHECK(ran == 1000);  // every index ran: the rest of the loop is not cut short
    try {
      errors.rethrow();
      FAIL("nothing was rethrown");
    } catch (const std::runtime_error& e) {
      CHECK(std::string(e.what()) == "particle 300");
    }
  }
  ParallelErrors none;
  CHECK_NOTHROW(none.rethrow());
}
