#pragma once
// One SRD time step, as a recipe (docs/MODEL.md section 3):
//   1. stream every particle over dt_c with the body force, bouncing back at
//      the walls;
//   2. shift the collision grid by a random vector;
//   3. bin the particles and collide: rotate relative velocities by +-alpha
//      per cell, virtual particles in wall-cut cells, thermostat;
//   4. every sort_interval steps, re-order the particles by cell.
// Streaming and binning are fused into one pass over the particles and the
// rotation is a second one; see SrdCollision for why the result does not
// depend on the number of threads.
//
// With colloids (ColloidDynamics) step 1 splits: solvent particles that may
// come within reach of a colloid during the interval are set aside while the
// others stream and are binned; the colloids and the set-aside particles then
// take N_MD velocity-Verlet steps together, and those particles are binned
// after them. The collision itself is unchanged (colloids do not take part).
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "colloids/ColloidDynamics.h"
#include "core/PhaseClock.h"
#include "core/StopSignal.h"
#include "sim/State.h"
#include "sim/Stepper.h"
#include "solvent/CellList.h"
#include "solvent/SrdCollision.h"

namespace clogsim {

/// The random grid shift of a step (zero when config.solvent.gridShift is off).
GridShift gridShiftOf(const Config& config, std::uint64_t step);

/// Particles per block of the fused stream-and-bin pass (they stay in the
/// first-level cache from the near test to the sums).
inline constexpr std::size_t kStreamBlock = 256;

/// The first half of the fused pass for the particles [b0, b0 + len), len <=
/// kStreamBlock: with colloids (md not null) the near test, which marks
/// isNear[j] and appends the near particles' indices to `near` (the MD moves
/// them), then the streaming of the others. Returns the mask the binning
/// skips (isNear, or null without colloids). One process and an MPI rank
/// both call it, so that every particle moves alike on either.
const std::uint8_t* nearTestAndStream(const Channel& channel, const ColloidDynamics* md, SolventParticles& p,
                                      std::size_t b0, std::size_t len, double dt, double g, std::uint8_t* isNear,
                                      std::uint8_t* scratch, std::vector<std::uint32_t>& near);

class Integrator : public Stepper {
 public:
  explicit Integrator(const Config& config);

  /// Advances the state by one collision interval.
  void step(State& state) override;
  /// One process: the signal it received, if any.
  StopVote voteStop(bool settled) override { return {StopSignal::received(), settled}; }

  /// The random grid shift of a given step (zero when switched off).
  GridShift gridShift(std::uint64_t step) const;

  /// Bytes the integrator holds per solvent particle (its scratch and cells).
  double bytesPerParticle(std::size_t particles) const;

  /// Wall time per phase of the step since construction, in step order:
  /// (name, seconds). Phases that run together in one pass are named as one.
  std::vector<std::pair<std::string, double>> phaseSeconds() const override;
  /// Estimate of the bytes one step moves between the cores and memory per
  /// solvent particle: every array a pass reads or writes, once per pass
  /// (the model is in Integrator.cpp).
  double bytesMovedPerParticleStep(std::size_t particles) const;

  /// The colloid MD, or null when colloids are off.
  const ColloidDynamics* colloidDynamics() const override { return dynamics_.get(); }

 private:
  Config config_;
  double g_;  ///< body force along +y, a0/t0^2
  Channel channel_;
  CellList cells_;  ///< the fixed grid's side of the cell list: the sort
  SrdCollision collision_;
  std::unique_ptr<ColloidDynamics> dynamics_;
  std::vector<std::uint32_t> near_[SrdCollision::kChunks];  // near solvent of each chunk
  std::vector<std::uint32_t> nearAll_;
  enum StepPhase : std::size_t { kStreamBin, kMd, kBinNear, kCellRotations, kRotate, kSort, kStepPhases };
  PhaseClock clock_{kStepPhases};
};

}  // namespace clogsim
