// The tiled, vectorised collision (SrdCollision) against the plain per-cell
// reference (ReferenceCollision): the same velocities to rounding on random
// particles, in bulk and wall-cut cells, in crowded cells (more particles
// than the kernel's random words) and on the thermostat's path.
#include <catch2/catch.hpp>
#include <cmath>

#include "TestSupport.h"
#include "core/Random.h"
#include "solvent/ReferenceCollision.h"
#include "solvent/SrdCollision.h"

using namespace clogsim;

namespace {

// n particles spread uniformly over the box, Maxwell velocities plus a shear
// flow; `crowd` more are packed into the cells around (crowdX, crowdY).
SolventParticles randomParticles(const Box& box, std::size_t n, std::size_t crowd, std::uint64_t seed) {
  SolventParticles p;
  p.resize(n + crowd);
  Rng rng(seed, RngStream::InitPosition, 0, 0);
  for (std::size_t i = 0; i < n + crowd; ++i) {
    const bool packed = i >= n;
    p.x[i] = packed ? 0.5 * box.lx + 2.0 * rng.uniform() - 1.0 : box.lx * rng.uniform();
    p.y[i] = packed ? 1.0 + 2.0 * rng.uniform() : box.ly * rng.uniform();
    p.vx[i] = rng.normal();
    p.vy[i] = rng.normal() + 0.3 * p.x[i] / box.lx;
  }
  return p;
}

// The collision as the integrator runs it: binned in chunks, rotations in a
// parallel region, then every particle rotated.
void tiledCollision(const Channel& ch, const SolventParams& sp, SolventParticles& p, const GridShift& s,
                    std::uint64_t seed, std::uint64_t step) {
  SrdCollision col(ch, sp);
#pragma omp parallel num_threads(2)
  {
#pragma omp single
    for (int k = 0; k < SrdCollision::kChunks; ++k) {
      std::size_t b, e;
      SrdCollision::chunkRange(k, p.size(), b, e);
      for (std::size_t i = b; i < e; ++i) col.bin(k, p, i, s);
    }
    col.computeRotations(seed, step);
  }
  for (std::size_t i = 0; i < p.size(); ++i) col.rotate(p, i);
}

// Largest velocity difference between the two paths over `steps` collisions
// with random shifts; also checks that the collision changed something.
double largestDifference(const Config& c, std::size_t crowd, int steps) {
  const Channel ch(c.box);
  SolventParticles a = randomParticles(c.box, static_cast<std::size_t>(c.solvent.density * c.box.lx * c.box.ly),
                                       crowd, c.run.seed);
  const SolventParticles start = a;
  SolventParticles b = a;
  double worst = 0.0;
  for (int step = 0; step < steps; ++step) {
    Rng shiftRng(c.run.seed, RngStream::GridShift, static_cast<std::uint64_t>(step), 0);
    const GridShift s{shiftRng.uniform(), shiftRng.uniform()};
    tiledCollision(ch, c.solvent, a, s, c.run.seed, static_cast<std::uint64_t>(step));
    referenceCollision(ch, c.solvent, b, s, c.run.seed, static_cast<std::uint64_t>(step));
    for (std::size_t i = 0; i < a.size(); ++i)
      worst = std::max({worst, std::fabs(a.vx[i] - b.vx[i]), std::fabs(a.vy[i] - b.vy[i])});
  }
  double moved = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) moved = std::max(moved, std::fabs(a.vx[i] - start.vx[i]));
  CHECK(moved > 0.1);  // the comparison is not between two untouched copies
  return worst;
}

}  // namespace

TEST_CASE("tiled collision equals the reference in a periodic box, with and without thermostat",
          "[unit][collision][reference]") {
  for (double alpha : {90.0, 130.0}) {
    for (Thermostat th : {Thermostat::None, Thermostat::MaxwellBoltzmannScaling}) {
      Config c = test::smallConfig(17, 23, XBoundary::Periodic);  // 391 cells: two tiles, the last one partial
      c.solvent.alphaDeg = alpha;
      c.solvent.thermostat = th;
      c.solvent.thermostatInterval = 1;
      INFO("alpha " << alpha << ", thermostat " << (th == Thermostat::None ? "off" : "on"));
      CHECK(largestDifference(c, 0, 4) < 1e-12);
    }
  }
}

TEST_CASE("tiled collision equals the reference in wall-cut cells, mirror and rest fill",
          "[unit][collision][reference]") {
  for (WallFill fill : {WallFill::Mirror, WallFill::Rest}) {
    Config c = test::smallConfig(12, 30, XBoundary::Walls);
    c.solvent.wallFill = fill;
    c.solvent.thermostatInterval = 2;  // steps 0 and 2 thermostatted, 1 and 3 not
    INFO("fill " << (fill == WallFill::Mirror ? "mirror" : "rest"));
    CHECK(largestDifference(c, 0, 4) < 1e-12);
  }
}

TEST_CASE("tiled collision equals the reference in crowded cells (more particles than random words)",
          "[unit][collision][reference]") {
  Config c = test::smallConfig(10, 10, XBoundary::Walls, 3.0);
  c.solvent.thermostatInterval = 1;
  CHECK(largestDifference(c, 120, 3) < 1e-12);  // ~30 particles in each of the four packed cells
}
