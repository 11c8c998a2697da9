#include "core/Threads.h"

#include <omp.h>
#include <sched.h>

#include <cstdlib>
#include <vector>

namespace clogsim {

int configureThreads(int requested, bool pin) {
  if (requested > 0) omp_set_num_threads(requested);
  const int threads = omp_get_max_threads();
  if (!pin || std::getenv("OMP_PROC_BIND") != nullptr) return threads;
  cpu_set_t allowed;
  if (sched_getaffinity(0, sizeof allowed, &allowed) != 0) return threads;
  std::vector<int> cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &allowed)) cpus.push_back(c);
  if (cpus.empty() || threads > static_cast<int>(cpus.size())) return threads;  // oversubscribed: leave it
#pragma omp parallel num_threads(threads)
  {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(cpus[static_cast<std::size_t>(omp_get_thread_num())], &one);
    sched_setaffinity(0, sizeof one, &one);
  }
  return threads;
}

}  // namespace clogsim
