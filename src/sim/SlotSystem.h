#pragma once
// The 3-D slot with its spheres: the SRD solvent (solvent/Srd3d.h) and, when
// colloids are on, the spheres and their MD (colloids/SphereDynamics.h),
// advanced together one collision interval at a time:
//   1. the MD's reach lists from the spheres' positions (beginInterval);
//   2. the solvent particles near a sphere are marked (collectNear);
//   3. N_MD MD steps move the spheres and those particles (integrate);
//   4. the solvent step streams every other particle, bins all of them and
//      collides (Srd3dSolvent::stepHolding).
// The spheres take no part in the collision: they meet the solvent only
// through the 48-24 repulsion. Without spheres it is the solvent's own step,
// bit for bit.
#include <cstdint>
#include <memory>

#include "colloids/ColloidParams.h"
#include "colloids/SphereDynamics.h"
#include "colloids/Spheres.h"
#include "solvent/Srd3d.h"

namespace clogsim {

class SlotSystem {
 public:
  /// A new slot: the solvent, then colloids.count spheres inserted (seed)
  /// and the solvent moved out of their shells. Throws ConfigError when they
  /// do not fit.
  SlotSystem(const SlotBox& box, const SolventParams& solvent, const ColloidParams& colloids, double g,
             std::uint64_t seed);

  void step();
  void advance(std::int64_t steps) {
    for (std::int64_t k = 0; k < steps; ++k) step();
  }
  /// Puts the solvent (and the spheres) on the clean slot's steady flow under
  /// g with viscosity nu (flow.initial_profile = "poiseuille"): v_y += the
  /// series solution at each particle's (x, z), so k/k0 starts near 1.
  void startOnCleanFlow(double g, double nu);
  /// The v_y that startOnCleanFlow adds at (x, z) (compiled once, so that an
  /// MPI rank's start, parallel/DistributedSlot.h, adds the same bits).
  static double cleanFlowVelocity(const Slot& slot, double x, double z, double g, double nu);
  /// The spheres' part of startOnCleanFlow: each at the clean flow's v_y at its centre.
  static void startSpheresOnCleanFlow(const Slot& slot, Spheres& s, double g, double nu);
  /// Continues from a saved state after `step` collision steps (and `step * N_MD` MD steps).
  void restore(SolventParticles3 p, Spheres s, std::uint64_t step);

  Srd3dSolvent& solvent() { return srd_; }
  const Srd3dSolvent& solvent() const { return srd_; }
  Spheres& spheres() { return spheres_; }
  const Spheres& spheres() const { return spheres_; }
  bool hasSpheres() const { return md_ != nullptr; }
  /// The MD (null without spheres).
  SphereDynamics* dynamics() { return md_.get(); }
  const SphereDynamics* dynamics() const { return md_.get(); }
  std::uint64_t stepsDone() const { return srd_.stepsDone(); }
  std::int64_t mdStepsDone() const { return static_cast<std::int64_t>(srd_.stepsDone()) * mdSteps_; }

 private:
  Srd3dSolvent srd_;
  Spheres spheres_;
  std::unique_ptr<SphereDynamics> md_;
  int mdSteps_;
  std::vector<std::uint8_t> held_;
  std::vector<std::uint32_t> near_;
};

}  // namespace clogsim
