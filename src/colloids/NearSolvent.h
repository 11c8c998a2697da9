#pragma once
// The solvent particles that may come within reach of a colloid during one
// collision interval ("near", ColloidDynamics.h), gathered out of the solvent
// arrays for the MD: positions, velocities, the colloid-solvent force on each
// at the last force evaluation, and for the sub-cycling rule the squared
// distance to the closest listed colloid and the 48-24 energy there.
#include <cstdint>
#include <vector>

#include "colloids/Colloids.h"
#include "core/ExactSum.h"
#include "geometry/Channel.h"
#include "solvent/SolventParticles.h"

namespace clogsim {

struct NearSolvent {
  std::vector<double> x, y, vx, vy;  ///< a0, a0/t0
  std::vector<double> fx, fy;        ///< force from the colloids, kT/a0
  std::vector<double> rmin2, phi;    ///< a0^2 to the closest listed colloid; kT

  std::size_t size() const { return x.size(); }
  /// Copies particles `index` of `p` in.
  void gather(const SolventParticles& p, const std::vector<std::uint32_t>& index);
  /// Copies them back out.
  void scatter(SolventParticles& p, const std::vector<std::uint32_t>& index) const;
};

/// |v|^2 above which a near solvent particle is taken as a numerical blow-up, (a0/t0)^2.
inline constexpr double kBlowUpSpeed2 = 1.0e4;

/// Throws std::runtime_error with the facts of a particle driven into a colloid
/// core (its speed, the nearest colloid, what to change).
[[noreturn]] void reportBlowUp(const Channel& channel, const Colloids& c, std::uint32_t particle, double x, double y,
                               double vx, double vy, std::int64_t mdStep);

/// Throws std::runtime_error: a colloid-solvent force term t on colloid
/// `colloid` beyond the exact sums' range, a numerical blow-up.
[[noreturn]] void reportForceRange(std::uint32_t colloid, double t);

/// Adds the force (or impulse) term t on colloid `colloid` to its exact sum
/// at acc (a core/ExactSum.h pair); out of range is a blow-up.
inline void addExactTerm(std::int64_t* acc, double t, std::uint32_t colloid) {
  if (!exact::inRange(t)) reportForceRange(colloid, t);
  exact::add(acc, t);
}

}  // namespace clogsim
