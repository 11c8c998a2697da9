#include "colloids/ColloidInsertion.h"

#include <cmath>
#include <string>

#include "core/Errors.h"
#include "core/Random.h"

namespace clogsim {
namespace {

double minimumSeparation2(const Box& box, const Colloids& col, double x, double y, std::size_t upto) {
  double best = 1e300;
  for (std::size_t i = 0; i < upto; ++i) {
    double dx = x - col.x[i];
    if (!box.walls()) dx = Box::minimumImage(dx, box.lx);
    const double dy = Box::minimumImage(y - col.y[i], box.ly);
    best = std::min(best, dx * dx + dy * dy);
  }
  return best;
}

}  // namespace

Colloids insertColloids(const Box& box, const SolventParams& solvent, const ColloidParams& p, std::uint64_t seed) {
  Colloids col;
  const std::size_t n = discCount(p, box.area());
  const double R = 0.5 * p.diameter, M = discMass(p, solvent);
  const double xlo = box.walls() ? R + p.insertGap : 0.0;
  const double xw = box.walls() ? box.lx - 2.0 * xlo : box.lx;
  const double minD = p.diameter + p.insertGap;
  const std::uint64_t maxAttempts = 1000 * static_cast<std::uint64_t>(n) + 100000;
  Rng rng(seed, RngStream::Colloids, 0, 0);
  std::uint64_t attempts = 0;
  while (col.size() < n) {
    if (++attempts > maxAttempts)
      throw ConfigError("colloids.area_fraction = " + std::to_string(p.areaFraction) + ": could insert only " +
                        std::to_string(col.size()) + " of " + std::to_string(n) + " discs without overlap in " +
                        std::to_string(maxAttempts) + " attempts; lower the area fraction or colloids.insert_gap");
    const double x = xlo + rng.uniform() * xw, y = rng.uniform() * box.ly;
    if (minimumSeparation2(box, col, x, y, col.size()) < minD * minD) continue;
    col.add(x, y, M, R);
  }
  const double sd = std::sqrt(solvent.kT / M);
  double px = 0.0, py = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    Rng v(seed, RngStream::Colloids, 1, static_cast<std::uint32_t>(i));
    col.vx[i] = sd * v.normal();
    col.vy[i] = sd * v.normal();
    px += col.vx[i];
    py += col.vy[i];
  }
  for (std::size_t i = 0; i < n; ++i) {
    col.vx[i] -= px / static_cast<double>(n);
    col.vy[i] -= py / static_cast<double>(n);
  }
  return col;
}

void relocateSolvent(const Box& box, std::uint64_t seed, const Colloids& colloids, double reach, SolventParticles& p) {
  const double r2 = reach * reach, lx = box.lx, ly = box.ly;
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (minimumSeparation2(box, colloids, p.x[j], p.y[j], colloids.size()) >= r2) continue;
    Rng rng(seed, RngStream::InitPosition, 1, static_cast<std::uint32_t>(j));
    do {
      p.x[j] = std::min(rng.uniform() * lx, std::nextafter(lx, 0.0));
      p.y[j] = std::min(rng.uniform() * ly, std::nextafter(ly, 0.0));
    } while (minimumSeparation2(box, colloids, p.x[j], p.y[j], colloids.size()) < r2);
  }
}

}  // namespace clogsim
