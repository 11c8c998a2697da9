#pragma once
// `clogsim bench srd`: the speed and memory figures of the SRD solvent.
#include "io/Config.h"

namespace clogsim {

struct BenchOptions {
  std::int64_t steps = 500;   ///< timed steps
  std::int64_t warmup = 50;   ///< untimed steps first (page faults, first sort)
};

/// Prints the benchmark lines to stdout; returns 0.
int benchSrd(const Config& config, const BenchOptions& options);

}  // namespace clogsim
