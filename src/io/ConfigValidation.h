#pragma once
// Checks a Config once, before a run writes anything: every key's own range
// (ConfigKeys.h; whether or not its feature is switched on), then the
// combinations (one driving, intervals that fit together, discs that fit the
// channel and can be inserted, a solvent that fits around them, a stable
// coupling), and the memory the box needs against what the machine has.
// Throws ConfigError with a message that says what to change.
#include <cstdint>

#include "sim/Config.h"

namespace clogsim {

/// The smallest disc mass other than 0 (= the displaced fluid), m.
inline constexpr double kMinDiscMass = 1e-3;
/// The largest fraction of the box the discs may keep the solvent out of
/// (their number times the area within the colloid-solvent reach).
inline constexpr double kMaxSolventExclusion = 0.5;

/// Every check below, the memory check with the machine's MemAvailable.
void validate(const Config& c);
/// Refuses a config whose estimated memory (sim/MemoryEstimate.h) exceeds
/// `availableBytes` ("this box needs 48 GB, 23 GB are available"); 0 = unknown, no check.
void validateMemory(const Config& c, std::uint64_t availableBytes);

}  // namespace clogsim
