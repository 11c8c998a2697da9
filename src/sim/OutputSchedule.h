#pragma once
// The steps at which the run's outputs read the solvent: one definition for
// the hooks that read it and for an MPI run's ranks, which reduce the
// solvent's moments on exactly these steps (parallel/DistributedSolvent.h).
#include <cstdint>

#include "sim/Config.h"

namespace clogsim {

/// A time-series row (timeseries.csv): every output.interval steps, and the last step.
inline bool seriesRowDue(const Config& c, std::uint64_t step) {
  return step % static_cast<std::uint64_t>(c.output.interval) == 0 ||
         step == static_cast<std::uint64_t>(c.run.steps);
}

/// A sample of the velocity profile (profile.csv): every output.sample_interval steps after run.warmup.
inline bool profileSampleDue(const Config& c, std::uint64_t step) {
  return static_cast<std::int64_t>(step) > c.run.warmup &&
         step % static_cast<std::uint64_t>(c.output.sampleInterval) == 0;
}

/// A sample of the VTK field series' averages: every output.field_sample_interval steps, when the series is on.
inline bool fieldSampleDue(const Config& c, std::uint64_t step) {
  return c.output.vtkInterval > 0 && step % static_cast<std::uint64_t>(c.output.fieldSampleInterval) == 0;
}

}  // namespace clogsim
