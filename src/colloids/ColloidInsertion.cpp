#include "colloids/ColloidInsertion.h"

#include <cmath>
#include <string>

#include "core/Random.h"

namespace clogsim {
namespace {

double minimumSeparation2(const Config& c, const Colloids& col, double x, double y, std::size_t upto) {
  double best = 1e300;
  for (std::size_t i = 0; i < upto; ++i) {
    double dx = x - col.x[i];
    if (!c.box.walls()) dx = Box::minimumImage(dx, c.box.lx);
    const double dy = Box::minimumImage(y - col.y[i], c.box.ly);
    best = std::min(best, dx * dx + dy * dy);
  }
  return best;
}

}  // namespace

Colloids insertColloids(const Config& config) {
  Colloids col;
  const std::size_t n = config.colloidCount();
  const ColloidParams& p = config.colloids;
  const double R = 0.5 * p.diameter, M = config.colloidMass();
  const double xlo = config.box.walls() ? R + p.insertGap : 0.0;
  const double xw = config.box.walls() ? config.box.lx - 2.0 * xlo : config.box.lx;
  const double minD = p.diameter + p.insertGap;
  const std::uint64_t maxAttempts = 1000 * static_cast<std::uint64_t>(n) + 100000;
  Rng rng(config.run.seed, RngStream::Colloids, 0, 0);
  std::uint64_t attempts = 0;
  while (col.size() < n) {
    if (++attempts > maxAttempts)
      throw ConfigError("colloids.area_fraction = " + std::to_string(p.areaFraction) + ": could insert only " +
                        std::to_string(col.size()) + " of " + std::to_string(n) + " discs without overlap in " +
                        std::to_string(maxAttempts) + " attempts; lower the area fraction or colloids.insert_gap");
    const double x = xlo + rng.uniform() * xw, y = rng.uniform() * config.box.ly;
    if (minimumSeparation2(config, col, x, y, col.size()) < minD * minD) continue;
    col.add(x, y, M, R);
  }
  const double sd = std::sqrt(config.solvent.kT / M);
  double px = 0.0, py = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    Rng v(config.run.seed, RngStream::Colloids, 1, static_cast<std::uint32_t>(i));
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

void relocateSolvent(const Config& config, const Colloids& colloids, double reach, SolventParticles& p) {
  const double r2 = reach * reach, lx = config.box.lx, ly = config.box.ly;
  for (std::size_t j = 0; j < p.size(); ++j) {
    if (minimumSeparation2(config, colloids, p.x[j], p.y[j], colloids.size()) >= r2) continue;
    Rng rng(config.run.seed, RngStream::InitPosition, 1, static_cast<std::uint32_t>(j));
    do {
      p.x[j] = std::min(rng.uniform() * lx, std::nextafter(lx, 0.0));
      p.y[j] = std::min(rng.uniform() * ly, std::nextafter(ly, 0.0));
    } while (minimumSeparation2(config, colloids, p.x[j], p.y[j], colloids.size()) < r2);
  }
}

}  // namespace clogsim
