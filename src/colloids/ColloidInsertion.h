#pragma once
// Initial colloids: random sequential insertion without overlap. Candidate
// centres are drawn uniformly (x at least R + insert_gap from a wall, any y)
// from one counter-based sequence; a candidate closer than
// sigma + insert_gap to an accepted disc is rejected. Velocities are
// Maxwell-Boltzmann at kT/M with the colloids' net momentum removed. Solvent
// particles inside the reach of the colloid-solvent repulsion are then drawn
// again, elsewhere, so that the solvent count stays N_f and nobody starts
// inside a repulsive shell.
#include "colloids/Colloids.h"
#include <cstdint>
#include <memory>

#include "colloids/ColloidParams.h"
#include "core/Box.h"
#include "solvent/SolventParticles.h"

namespace clogsim {

/// Inserts discCount(p, box area) discs, their draws keyed by `seed`; throws
/// ConfigError if they do not fit.
Colloids insertColloids(const Box& box, const SolventParams& solvent, const ColloidParams& p, std::uint64_t seed);

/// Draws per solvent particle before relocateSolvent gives up.
inline constexpr int kMaxRelocationDraws = 100000;

/// Re-draws solvent particles that lie within `reach` of a colloid centre;
/// throws ConfigError when one finds no room in kMaxRelocationDraws draws.
/// Both loops call StopSignal::checkStop (SIGINT / SIGTERM end them).
/// Particle j's draws are keyed by j: SolventRelocation::place(j, ...).
void relocateSolvent(const Box& box, std::uint64_t seed, const Colloids& colloids, double reach, SolventParticles& p);

/// relocateSolvent one particle at a time: what an MPI rank uses to build
/// its own slab of the initial state, particle by particle.
class SolventRelocation {
 public:
  SolventRelocation(const Box& box, std::uint64_t seed, const Colloids& colloids, double reach);
  ~SolventRelocation();
  /// Re-draws (x, y) of the solvent particle `id` while it lies within the
  /// reach of a colloid; throws ConfigError after kMaxRelocationDraws draws.
  void place(std::uint32_t id, double& x, double& y) const;

 private:
  struct Grid;
  const Box box_;
  const std::uint64_t seed_;
  const Colloids& colloids_;
  const double reach_, r2_;
  std::unique_ptr<Grid> grid_;
};

}  // namespace clogsim
