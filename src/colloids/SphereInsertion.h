#pragma once
// The initial spheres of a 3-D slot: random sequential insertion without
// overlap, the 3-D counterpart of ColloidInsertion.h. Candidate centres are
// drawn uniformly (at least R + insert_gap from every walled side); a
// candidate closer than sigma + insert_gap to an accepted sphere is
// rejected. Velocities are Maxwell-Boltzmann at kT/M, the spheres' net
// momentum removed. Solvent particles inside the reach of the sphere-solvent
// repulsion are then drawn again, elsewhere, so the solvent count stays.
#include <cstdint>
#include <memory>

#include "colloids/ColloidParams.h"
#include "colloids/Spheres.h"
#include "geometry/Slot.h"
#include "solvent/Srd3d.h"

namespace clogsim {

/// M of a sphere: colloids.mass, else the displaced fluid, rho pi sigma^3 / 6.
double sphereMass(const ColloidParams& p, const SolventParams& solvent);

/// Inserts colloids.count spheres, their draws keyed by `seed`; throws
/// ConfigError if they do not fit.
Spheres insertSpheres(const Slot& slot, const SolventParams& solvent, const ColloidParams& p, std::uint64_t seed);

/// Re-draws the solvent particles within `reach` of a sphere centre; throws
/// ConfigError when one finds no room.
void relocateSolvent3(const Slot& slot, std::uint64_t seed, const Spheres& s, double reach, SolventParticles3& p);

/// relocateSolvent3 one particle at a time: particle `id` at (x, y, z) is
/// moved (its draws keyed by seed and id) when it lies within the reach of
/// a sphere. An MPI rank places the particles of its rows with it, with the
/// bits one process gives them.
class SolventRelocation3 {
 public:
  SolventRelocation3(const Slot& slot, std::uint64_t seed, const Spheres& s, double reach);
  ~SolventRelocation3();
  void place(std::uint32_t id, double& x, double& y, double& z) const;

 private:
  struct Grid;
  const Slot& slot_;
  std::uint64_t seed_;
  const Spheres& spheres_;
  double reach2_;
  std::unique_ptr<Grid> grid_;
};

}  // namespace clogsim
