#pragma once
// Checks a Config once, before a run writes anything: every key's own range
// (ConfigKeys.h; whether or not its feature is switched on), then the
// combinations (one driving, intervals that fit together, discs that fit the
// channel and can be inserted, a stable coupling). Throws ConfigError with a
// message that says what to change.
#include "sim/Config.h"

namespace clogsim {

void validate(const Config& c);

}  // namespace clogsim
