#include "parallel/MpiWorld.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdlib>
#include <thread>

#ifdef CLOGSIM_HAVE_MPI
#include <mpi.h>
#endif

namespace clogsim::mpi {
namespace {
bool started = false;
bool runningNow = false;
bool reporterNow = false;
}  // namespace

bool launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

void init(int& argc, char**& argv) {
#ifdef CLOGSIM_HAVE_MPI
  if (started || !launched()) return;
  // More ranks than cores on this machine (mpirun --oversubscribe: tests,
  // counting messages): a rank that waits must yield its core, or the busy
  // polling of the waiting ranks starves the one they wait for (measured: a
  // 300-step run of 3 ranks on 2 cores did not finish in 5 minutes).
  const unsigned cores = std::thread::hardware_concurrency();
  if (cores > 0 && static_cast<unsigned>(localSize()) > cores) ::setenv("OMPI_MCA_mpi_yield_when_idle", "1", 0);
  int provided = 0;
  // Only the main thread calls MPI, outside the OpenMP regions.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  started = true;
#else
  (void)argc;
  (void)argv;
#endif
}

void finalize() {
#ifdef CLOGSIM_HAVE_MPI
  if (started) MPI_Finalize();
  started = false;
#endif
}

bool active() { return started; }

int rank() {
#ifdef CLOGSIM_HAVE_MPI
  if (started) {
    int r = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &r);
    return r;
  }
#endif
  return 0;
}

int size() {
#ifdef CLOGSIM_HAVE_MPI
  if (started) {
    int n = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &n);
    return n;
  }
#endif
  return 1;
}

int localSize() {
  for (const char* v : {"OMPI_COMM_WORLD_LOCAL_SIZE", "MPI_LOCALNRANKS", "SLURM_NTASKS_PER_NODE"})
    if (const char* s = std::getenv(v)) {
      const int n = std::atoi(s);
      if (n > 0) return n;
    }
  return size();
}

void abortAll(int code) {
#ifdef CLOGSIM_HAVE_MPI
  if (started) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

int firstFailingRank(bool failed) {
  int first = failed ? rank() : size();
#ifdef CLOGSIM_HAVE_MPI
  if (started) {
    const int mine = first;
    MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
  }
#endif
  return first < size() ? first : -1;
}

void broadcastBytes(std::string& bytes) {
#ifdef CLOGSIM_HAVE_MPI
  if (!started) return;
  long long n = static_cast<long long>(bytes.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  bytes.resize(static_cast<std::size_t>(n));
  constexpr long long kPiece = 1LL << 30;  // MPI counts are ints
  for (long long at = 0; at < n; at += kPiece)
    MPI_Bcast(bytes.data() + at, static_cast<int>(std::min(kPiece, n - at)), MPI_BYTE, 0, MPI_COMM_WORLD);
#else
  (void)bytes;
#endif
}

std::pair<long long, long long> peakMemory() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  const long long mine = static_cast<long long>(u.ru_maxrss) * 1024;  // ru_maxrss is in KiB
  long long first = mine, others = 0;
#ifdef CLOGSIM_HAVE_MPI
  if (started) {
    const long long other = rank() == 0 ? 0 : mine;
    MPI_Allreduce(&other, &others, 1, MPI_LONG_LONG, MPI_MAX, MPI_COMM_WORLD);
    MPI_Bcast(&first, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  }
#endif
  return {first, others};
}

int broadcast(int value, int root) {
#ifdef CLOGSIM_HAVE_MPI
  if (started) MPI_Bcast(&value, 1, MPI_INT, root, MPI_COMM_WORLD);
#else
  (void)root;
#endif
  return value;
}

void setReporter(bool r) { reporterNow = r; }
bool reporter() { return reporterNow || rank() == 0; }

void setRunning(bool r) { runningNow = r; }
bool running() { return runningNow; }

std::string where() {
  if (!started) return "";
  return "rank " + std::to_string(rank()) + " of " + std::to_string(size());
}

}  // namespace clogsim::mpi
