#pragma once
// `clogsim bench memory`: this machine's memory bandwidth, measured as the
// STREAM benchmark does with its triad a[i] = b[i] + s c[i] over three
// arrays of doubles (24 bytes per element counted: two reads, one write).
// Used by the SRD benches to say how close a run comes to the bandwidth
// limit.
#include <cstddef>

namespace clogsim {

struct Bandwidth {
  double gbPerSecond = 0.0;   ///< best of the repeats, 1e9 bytes/s
  std::size_t arrayBytes = 0; ///< bytes of each of the three arrays
  int threads = 1;
};

/// Best triad bandwidth over `repeats` passes on `threads` OpenMP threads
/// (first touch by the same threads, so pages sit where they are used).
Bandwidth measureTriad(std::size_t arrayBytes, int threads, int repeats);

/// Prints the triad at 1 and 2 threads (or the given thread count), for
/// arrays far larger than the caches and for arrays of `cacheBytes`; returns 0.
int benchMemory(std::size_t largeBytes, int repeats);

}  // namespace clogsim
