#include "colloids/ColloidParams.h"

#include <cmath>
#include <numbers>

namespace clogsim {

std::size_t discCount(const ColloidParams& p, double area) {
  if (p.count > 0) return static_cast<std::size_t>(p.count);
  const double r = 0.5 * p.diameter;
  return static_cast<std::size_t>(std::llround(p.areaFraction * area / (std::numbers::pi * r * r)));
}

double discMass(const ColloidParams& p, const SolventParams& solvent) {
  if (p.mass > 0.0) return p.mass;
  const double r = 0.5 * p.diameter;
  return solvent.density * solvent.mass * std::numbers::pi * r * r;
}

}  // namespace clogsim
