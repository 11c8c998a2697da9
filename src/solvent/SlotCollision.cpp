#include "solvent/SlotCollision.h"

#include "core/Units.h"

namespace clogsim {

GridShift3 slotGridShift(const SolventParams& params, std::uint64_t seed, std::uint64_t step) {
  if (!params.gridShift) return {};
  Rng rng(seed, RngStream::GridShift, step, 0);
  const double sx = rng.uniform(), sy = rng.uniform();
  return {sx, sy, rng.uniform()};
}

SlotCellRule::SlotCellRule(const Slot& slot, const SolventParams& params, std::uint64_t seed)
    : slot_(slot), params_(params), seed_(seed), key_(Rng::key(seed)) {
  const double alpha = units::degToRad(params.alphaDeg);
  cosA_ = std::cos(alpha);
  sinA_ = std::sin(alpha);
}

void SlotCellRule::beginStep(std::uint64_t step) {
  step_ = step;
  thermostat_ = params_.thermostat == Thermostat::MaxwellBoltzmannScaling &&
                step % static_cast<std::uint64_t>(params_.thermostatInterval) == 0;
}

}  // namespace clogsim
