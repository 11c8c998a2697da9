#include "sim/SlotSystem.h"

#include <utility>

#include "colloids/SphereInsertion.h"
#include "core/Errors.h"

namespace clogsim {

SlotSystem::SlotSystem(const SlotBox& box, const SolventParams& solvent, const ColloidParams& colloids, double g,
                       std::uint64_t seed)
    : srd_(box, solvent, g, seed), mdSteps_(colloids.mdSteps) {
  if (colloids.count <= 0) return;
  md_ = std::make_unique<SphereDynamics>(srd_.slot(), solvent, colloids, g);
  spheres_ = insertSpheres(srd_.slot(), solvent, colloids, seed);
  relocateSolvent3(srd_.slot(), seed, spheres_, md_->solventRepulsion().reach(), srd_.particles());
}

void SlotSystem::step() {
  if (!md_) {
    srd_.step();
    return;
  }
  md_->beginInterval(spheres_);
  md_->collectNear(srd_.particles(), held_, near_);
  md_->integrate(spheres_, srd_.particles(), near_, mdStepsDone());
  srd_.stepHolding(held_);
}

void SlotSystem::startOnCleanFlow(double g, double nu) {
  const Slot& slot = srd_.slot();
  SolventParticles3& p = srd_.particles();
  for (std::size_t i = 0; i < p.size(); ++i) p.vy[i] += cleanFlowVelocity(slot, p.x[i], p.z[i], g, nu);
  startSpheresOnCleanFlow(slot, spheres_, g, nu);
}

void SlotSystem::startSpheresOnCleanFlow(const Slot& slot, Spheres& s, double g, double nu) {
  for (std::size_t i = 0; i < s.size(); ++i) s.vy[i] = cleanFlowVelocity(slot, s.x[i], s.z[i], g, nu);
}

double SlotSystem::cleanFlowVelocity(const Slot& slot, double x, double z, double g, double nu) {
  return slot.cleanVelocity(x, z, g, nu);
}

void SlotSystem::restore(SolventParticles3 p, Spheres s, std::uint64_t step) {
  if (s.size() != spheres_.size())
    throw ConfigError("the saved slot holds " + std::to_string(s.size()) + " spheres, its config " +
                      std::to_string(spheres_.size()));
  srd_.restore(std::move(p), step);
  spheres_ = std::move(s);
}

}  // namespace clogsim
