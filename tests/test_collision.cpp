// One SRD collision on hand-made cells: conservation to rounding and the
// rotation by exactly +-alpha about the cell's centre-of-mass velocity.
#include <catch2/catch.hpp>
#include <cmath>

#include "TestSupport.h"
#include "solvent/SrdCollision.h"

using namespace clogsim;

namespace {

// Puts `n` particles with the given velocities into cell (0, 0) of a 2 x 2
// periodic box, collides once without grid shift and returns the particles.
SolventParticles collideOneCell(const std::vector<double>& vx, const std::vector<double>& vy, Thermostat th,
                                double alphaDeg, std::uint64_t step = 0) {
  Config c = test::smallConfig(2, 2, XBoundary::Periodic);
  c.solvent.thermostat = th;
  c.solvent.alphaDeg = alphaDeg;
  SolventParticles p;
  p.resize(vx.size());
  for (std::size_t i = 0; i < vx.size(); ++i) {
    p.x[i] = 0.1 + 0.2 * static_cast<double>(i);
    p.y[i] = 0.3 + 0.1 * static_cast<double>(i);
    p.vx[i] = vx[i];
    p.vy[i] = vy[i];
  }
  SrdCollision col(Channel(c.box), c.solvent);
  const GridShift none{};
#pragma omp parallel num_threads(1)
  {
    for (std::size_t i = 0; i < p.size(); ++i) col.bin(0, p, i, none);
    col.computeRotations(c.run.seed, step);
  }
  for (std::size_t i = 0; i < p.size(); ++i) col.rotate(p, i);
  return p;
}

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

}  // namespace

TEST_CASE("one collision of a 4-particle cell conserves momentum and energy to 1e-12", "[unit][collision]") {
  const std::vector<double> vx{1.3, -0.4, 0.25, 2.0}, vy{-0.7, 0.9, 1.6, -0.2};
  const double px = sum(vx), py = sum(vy);
  double e0 = 0;
  for (std::size_t i = 0; i < 4; ++i) e0 += 0.5 * (vx[i] * vx[i] + vy[i] * vy[i]);
  for (double alpha : {90.0, 130.0}) {
    for (std::uint64_t step = 0; step < 8; ++step) {  // both rotation signs occur
      const SolventParticles p = collideOneCell(vx, vy, Thermostat::None, alpha, step);
      CHECK(std::fabs(sum(p.vx) - px) < 1e-12);
      CHECK(std::fabs(sum(p.vy) - py) < 1e-12);
      CHECK(std::fabs(test::kineticEnergy(p) - e0) < 1e-12 * e0);
      // Each relative velocity is rotated by +alpha or -alpha, the same sign for all.
      const double ux = px / 4, uy = py / 4, a = alpha * M_PI / 180.0;
      int sign = 0;
      for (std::size_t i = 0; i < 4; ++i) {
        const double dx = vx[i] - ux, dy = vy[i] - uy;
        const double ex = p.vx[i] - ux, ey = p.vy[i] - uy;
        const double cross = dx * ey - dy * ex, dot = dx * ex + dy * ey;
        const double angle = std::atan2(cross, dot);
        CHECK(std::fabs(std::fabs(angle) - a) < 1e-12);
        const int s = angle > 0 ? 1 : -1;
        if (sign == 0) sign = s;
        CHECK(s == sign);
      }
    }
  }
}

TEST_CASE("the thermostat rescales relative velocities but keeps the cell momentum", "[unit][collision]") {
  const std::vector<double> vx{3.0, -2.0, 0.5, 1.0, -0.1}, vy{0.4, 2.2, -3.0, 0.0, 1.1};
  const SolventParticles p = collideOneCell(vx, vy, Thermostat::MaxwellBoltzmannScaling, 130.0);
  CHECK(std::fabs(sum(p.vx) - sum(vx)) < 1e-12);
  CHECK(std::fabs(sum(p.vy) - sum(vy)) < 1e-12);
  double e0 = 0;
  for (std::size_t i = 0; i < vx.size(); ++i) e0 += 0.5 * (vx[i] * vx[i] + vy[i] * vy[i]);
  CHECK(std::fabs(test::kineticEnergy(p) - e0) > 1e-6);  // the energy did change
}

TEST_CASE("cell sums are split into chunks and added in order", "[unit][collision]") {
  // Binning half of the particles into chunk 1 must give the same rotation.
  Config c = test::smallConfig(2, 2, XBoundary::Periodic);
  c.solvent.thermostat = Thermostat::None;
  SolventParticles p, q;
  p.resize(6);
  for (std::size_t i = 0; i < 6; ++i) {
    p.x[i] = 0.5;
    p.y[i] = 0.5;
    p.vx[i] = 0.25 * static_cast<double>(i);
    p.vy[i] = -0.5 * static_cast<double>(i) + 1.0;
  }
  q = p;
  SrdCollision a(Channel(c.box), c.solvent), b(Channel(c.box), c.solvent);
#pragma omp parallel num_threads(1)
  {
    for (std::size_t i = 0; i < 6; ++i) {
      a.bin(0, p, i, {});
      b.bin(i < 4 ? 0 : 1, q, i, {});
    }
    a.computeRotations(1, 0);
    b.computeRotations(1, 0);
  }
  for (std::size_t i = 0; i < 6; ++i) {
    a.rotate(p, i);
    b.rotate(q, i);
    CHECK(p.vx[i] == Approx(q.vx[i]).margin(1e-14));
    CHECK(p.vy[i] == Approx(q.vy[i]).margin(1e-14));
  }
}
