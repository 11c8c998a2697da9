#pragma once
// OpenMP thread set-up shared by every command.
namespace clogsim {

/// Uses `requested` threads (0: OMP_NUM_THREADS, else all cores) and, unless
/// the user set OMP_PROC_BIND, pins thread i to the i-th allowed CPU: on the
/// 2-core target an unpinned team migrates and loses about 20 % of its speed.
/// Returns the number of threads. `pin` false: no pinning (the ranks of an
/// MPI job on one machine would all pin to the first CPUs).
int configureThreads(int requested, bool pin = true);

}  // namespace clogsim
