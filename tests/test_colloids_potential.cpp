// Colloid potentials against numbers: the double-Yukawa well depth for every
// study value of eps_cc, and every force against a finite-difference
// derivative of its energy.
#include <catch2/catch.hpp>
#include <cmath>

#include "io/ConfigValidation.h"
#include "TestSupport.h"
#include "colloids/DoubleYukawa.h"
#include "colloids/SolventRepulsion.h"
#include "colloids/WallPotential.h"

using namespace clogsim;

namespace {

// Fourth-order central difference of -dE/dr.
template <class E>
double minusDerivative(E energy, double r, double h) {
  return -(8.0 * (energy(r + h) - energy(r - h)) - (energy(r + 2 * h) - energy(r - 2 * h))) / (12.0 * h);
}

DoubleYukawa defaultPair(double eps) {
  Config c;
  c.colloids.epsCC = eps;
  return pairPotential(c.colloids);
}

}  // namespace

TEST_CASE("double Yukawa: the minimum of the shifted-force potential is -eps_cc at r_m", "[colloids][potential]") {
  for (double eps : {2.0, 5.0, 10.0, 20.0, 50.0}) {
    const DoubleYukawa p = defaultPair(eps);
    double emin = 1e300, rmin = 0;
    for (double r = 2.5; r < p.cutoff(); r += 1e-5) {
      const double e = p.energy(r);
      if (e < emin) {
        emin = e;
        rmin = r;
      }
    }
    INFO("eps_cc = " << eps << ": min " << emin << " at r = " << rmin << "; eps_R = " << p.epsR()
                     << ", eps_A = " << p.epsA());
    CHECK(std::fabs(-emin / eps - 1.0) < 0.005);
    CHECK(std::fabs(rmin - 3.1) < 1e-3);
    CHECK(p.energy(p.cutoff() - 1e-12) == Approx(0.0).margin(1e-9 * eps));
    CHECK(p.energy(p.cutoff()) == 0.0);
    CHECK(p.energy(2.9) > 0.0);  // repulsive inside contact
    CHECK(p.energy(p.bondDistance()) == Approx(-0.5 * eps).epsilon(1e-9));
  }
}

TEST_CASE("double Yukawa: a shape without a minimum is refused", "[colloids][potential]") {
  CHECK_THROWS_AS(DoubleYukawa(3.0, 3.1, 6.0, 6.0, 4.5, 10.0), std::invalid_argument);
  CHECK_THROWS_AS(DoubleYukawa(3.0, 3.1, 3.0, 6.0, 4.5, 10.0), std::invalid_argument);
  CHECK_THROWS_AS(DoubleYukawa(3.0, 4.6, 12.0, 6.0, 4.5, 10.0), std::invalid_argument);
  Config c;
  c.colloids.kRepulsive = 5.0;
  CHECK_THROWS_AS(pairPotential(c.colloids), std::invalid_argument);
  CHECK_THROWS_WITH(validate(c), Catch::Contains("colloids.k_repulsive = 5"));
}

TEST_CASE("every colloid force equals minus the derivative of its energy", "[colloids][potential]") {
  const double h = 1e-4;
  auto check = [&](const char* what, auto energy, auto force, double r0, double r1) {
    double worst = 0.0;
    for (double r = r0; r < r1; r += (r1 - r0) / 97.0) {
      const double f = force(r), fd = minusDerivative(energy, r, h);
      if (std::fabs(f) < 1e-6) continue;  // at the minimum the relative error means nothing
      worst = std::max(worst, std::fabs(fd - f) / std::fabs(f));
    }
    INFO(what << ": worst relative error " << worst);
    CHECK(worst < 1e-6);
  };
  for (double eps : {2.0, 10.0, 50.0}) {
    const DoubleYukawa p = defaultPair(eps);
    check("pair", [&](double r) { return p.energy(r); }, [&](double r) { return p.forceOverR(r * r) * r; }, 2.8,
          p.cutoff() - 3 * h);
    const WallPotential coated(WallMode::Coated, 1.5, 2.5, p);
    check("coated wall", [&](double x) { return coated.energy(x); }, [&](double x) { return coated.force(x); },
          1.4, 0.5 * p.cutoff() - 3 * h);
  }
  const SolventRepulsion cs(2.5, 1.3);
  CHECK(cs.reach() == Approx(1.3 * std::pow(2.0, 1.0 / 24.0)));
  check("colloid-solvent", [&](double r) { return cs.energy(r * r); },
        [&](double r) { return cs.forceOverR(r * r) * r; }, 1.2, cs.reach() - 3 * h);
  CHECK(cs.energy(1.2 * 1.2) > 300.0);  // nothing thermal gets inside 1.2
  const WallPotential rep(WallMode::Repulsive, 1.5, 2.5, defaultPair(10));
  check("repulsive wall", [&](double x) { return rep.energy(x); }, [&](double x) { return rep.force(x); }, 1.4,
        rep.reach() - 3 * h);
}
