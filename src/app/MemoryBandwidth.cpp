#include "app/MemoryBandwidth.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>

#include "core/Files.h"
#include "core/StopSignal.h"

namespace clogsim {

Bandwidth measureTriad(std::size_t arrayBytes, int threads, int repeats) {
  const auto n = static_cast<std::ptrdiff_t>(arrayBytes / sizeof(double));
  // Not std::vector: its value-initialisation would touch every page on one thread.
  const std::unique_ptr<double[]> a(new double[static_cast<std::size_t>(n)]),
      b(new double[static_cast<std::size_t>(n)]), c(new double[static_cast<std::size_t>(n)]);
  double* pa = a.get();
  double* pb = b.get();
  double* pc = c.get();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::ptrdiff_t i = 0; i < n; ++i) {
    pa[i] = 0.0;
    pb[i] = 1.0;
    pc[i] = 2.0;
  }
  // Short arrays are timed over several passes, so that a pass is never
  // shorter than the clock's resolution allows to trust.
  const int inner = static_cast<int>(std::max<std::size_t>(1, (64u << 20) / std::max<std::size_t>(arrayBytes, 1)));
  double best = 1e300;
  const double s = 3.0;
  for (int r = 0; r < repeats; ++r) {
    StopSignal::checkStop("the memory benchmark");
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < inner; ++k) {
#pragma omp parallel for schedule(static) num_threads(threads)
      for (std::ptrdiff_t i = 0; i < n; ++i) pa[i] = pb[i] + s * pc[i];
      pb[k % n] += 1e-300;  // keep the passes from being merged
    }
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() / inner);
  }
  volatile double sink = pa[n / 2];
  (void)sink;
  return {3.0 * static_cast<double>(n) * sizeof(double) / best / 1e9, arrayBytes, threads};
}

int benchMemory(std::size_t largeBytes, int repeats) {
  std::printf("%s\n", versionString().c_str());
  std::printf("bench memory: STREAM-like triad a = b + s c over three arrays of doubles, 24 bytes per element "
              "counted, best of %d\n",
              repeats);
  std::printf("%-28s %8s %10s\n", "arrays", "threads", "GB/s");
  const std::size_t sizes[] = {largeBytes, std::size_t{4} << 20};
  for (const std::size_t bytes : sizes)
    for (int t = 1; t <= 2; ++t) {
      const Bandwidth b = measureTriad(bytes, t, repeats);
      std::printf("3 x %-6.0f MiB %s %8d %10.1f\n", static_cast<double>(bytes) / 1048576.0,
                  bytes == largeBytes ? "(memory)  " : "(in cache)", t, b.gbPerSecond);
    }
  return 0;
}

}  // namespace clogsim
