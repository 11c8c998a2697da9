#include "parallel/MpiWorld.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include "core/Errors.h"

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

void failTogether(const std::string& error, const std::string& elsewhere) {
  const int first = firstFailingRank(!error.empty());
  if (first < 0) return;
  if (rank() == first) throw IoError(error);
#ifdef CLOGSIM_HAVE_MPI
  if (started && running()) MPI_Barrier(MPI_COMM_WORLD);  // never met: the failing rank ends the job (main.cpp)
#endif
  throw IoError(elsewhere);
}

void exchangeWithNeighbours(const void* toLeft, const void* toRight, void* fromLeft, void* fromRight,
                            std::size_t bytes, int left, int right) {
#ifdef CLOGSIM_HAVE_MPI
  if (started) {
    const int n = static_cast<int>(bytes);
    enum { kGoingLeft = 71, kGoingRight = 72 };
    MPI_Sendrecv(toLeft, n, MPI_BYTE, left, kGoingLeft, fromRight, n, MPI_BYTE, right, kGoingLeft, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE);
    MPI_Sendrecv(toRight, n, MPI_BYTE, right, kGoingRight, fromLeft, n, MPI_BYTE, left, kGoingRight, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE);
    return;
  }
#endif
  (void)left, (void)right;
  std::memcpy(fromRight, toLeft, bytes);  // one rank: its own neighbour on both sides
  std::memcpy(fromLeft, toRight, bytes);
}

void gatherBytesToRoot(const void* mine, std::size_t count, std::size_t size, std::string& out) {
#ifdef CLOGSIM_HAVE_MPI
  if (started) {
    // Counted in values of `size` bytes (a contiguous type), not in bytes: MPI's counts are ints.
    MPI_Datatype value;
    MPI_Type_contiguous(static_cast<int>(size), MPI_BYTE, &value);
    MPI_Type_commit(&value);
    const int n = static_cast<int>(count);
    std::vector<int> counts(rank() == 0 ? static_cast<std::size_t>(mpi::size()) : 0), offsets(counts.size());
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
    int all = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) offsets[r] = all, all += counts[r];
    out.assign(static_cast<std::size_t>(all) * size, '\0');
    MPI_Gatherv(mine, n, value, out.data(), counts.data(), offsets.data(), value, 0, MPI_COMM_WORLD);
    MPI_Type_free(&value);
    return;
  }
#endif
  out.assign(static_cast<const char*>(mine), count * size);
}

std::string sendReceiveBytes(const void* out, std::size_t bytes, int to, int from, int tag) {
#ifdef CLOGSIM_HAVE_MPI
  if (started) {
    long long sendCount = static_cast<long long>(bytes), recvCount = 0;
    MPI_Sendrecv(&sendCount, 1, MPI_LONG_LONG, to, tag, &recvCount, 1, MPI_LONG_LONG, from, tag, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE);
    std::string in(static_cast<std::size_t>(recvCount), '\0');
    MPI_Sendrecv(out, static_cast<int>(bytes), MPI_BYTE, to, tag + 1, in.data(), static_cast<int>(in.size()), MPI_BYTE,
                 from, tag + 1, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return in;
  }
#endif
  (void)to, (void)from, (void)tag;
  return std::string(static_cast<const char*>(out), bytes);
}

std::vector<double> allToAll(const std::vector<double>& out, const std::vector<int>& sendCounts) {
#ifdef CLOGSIM_HAVE_MPI
  if (started && size() > 1) {
    const std::size_t ranks = sendCounts.size();
    std::vector<int> sendOffsets(ranks, 0), recvCounts(ranks), recvOffsets(ranks, 0);
    for (std::size_t r = 1; r < ranks; ++r) sendOffsets[r] = sendOffsets[r - 1] + sendCounts[r - 1];
    MPI_Alltoall(sendCounts.data(), 1, MPI_INT, recvCounts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    for (std::size_t r = 1; r < ranks; ++r) recvOffsets[r] = recvOffsets[r - 1] + recvCounts[r - 1];
    std::vector<double> in(static_cast<std::size_t>(recvOffsets.back() + recvCounts.back()));
    MPI_Alltoallv(out.data(), sendCounts.data(), sendOffsets.data(), MPI_DOUBLE, in.data(), recvCounts.data(),
                  recvOffsets.data(), MPI_DOUBLE, MPI_COMM_WORLD);
    return in;
  }
#endif
  (void)sendCounts;
  return out;
}

namespace {
#ifdef CLOGSIM_HAVE_MPI
template <class T>
void sumOntoRoot(std::vector<T>& values, MPI_Datatype type) {
  if (!started) return;
  const int n = static_cast<int>(values.size());
  if (rank() == 0)
    MPI_Reduce(MPI_IN_PLACE, values.data(), n, type, MPI_SUM, 0, MPI_COMM_WORLD);
  else
    MPI_Reduce(values.data(), nullptr, n, type, MPI_SUM, 0, MPI_COMM_WORLD);
}
#endif
}  // namespace

void sumToRoot(std::vector<double>& values) {
#ifdef CLOGSIM_HAVE_MPI
  sumOntoRoot(values, MPI_DOUBLE);
#else
  (void)values;
#endif
}

void sumToRoot(std::vector<std::int64_t>& values) {
#ifdef CLOGSIM_HAVE_MPI
  sumOntoRoot(values, MPI_INT64_T);
#else
  (void)values;
#endif
}

void sumOverRanks(std::int64_t* values, std::size_t n) {
#ifdef CLOGSIM_HAVE_MPI
  if (started) MPI_Allreduce(MPI_IN_PLACE, values, static_cast<int>(n), MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
#else
  (void)values;
  (void)n;
#endif
}

void CountedSum::operator()(std::int64_t* values, std::size_t n) {
  const auto t0 = std::chrono::steady_clock::now();
  sumOverRanks(values, n);
  seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ++calls;
  bytes += n * sizeof(std::int64_t);
}

int maxOverRanks(int value) {
#ifdef CLOGSIM_HAVE_MPI
  if (started) {
    int out = value;
    MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    return out;
  }
#endif
  return value;
}

std::vector<double> scatterFromRoot(const std::vector<double>& all, const std::vector<int>& counts) {
  const int me = rank();
  std::vector<double> mine(static_cast<std::size_t>(counts[static_cast<std::size_t>(me)]));
#ifdef CLOGSIM_HAVE_MPI
  if (started) {
    std::vector<int> offsets(counts.size());
    int at = 0;
    for (std::size_t r = 0; r < counts.size(); ++r) offsets[r] = at, at += counts[r];
    MPI_Scatterv(all.data(), counts.data(), offsets.data(), MPI_DOUBLE, mine.data(), counts[static_cast<std::size_t>(me)],
                 MPI_DOUBLE, 0, MPI_COMM_WORLD);
    return mine;
  }
#endif
  std::copy(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(mine.size()), mine.begin());
  return mine;
}

namespace {
constexpr std::size_t kPiece = std::size_t{1} << 26;  // doubles per message of scatterRecords: counts are ints
}  // namespace

std::vector<double> scatterRecords(std::size_t n, std::size_t fields, const std::function<int(std::size_t)>& owner,
                                   const std::function<void(std::size_t, double*)>& pack) {
  const int me = rank(), ranks = size();
  std::vector<double> mine;
  if (me == 0) {
    // A counting sort of the records by owner (stable: rank 0's order within each).
    std::vector<std::uint32_t> to(n), order(n);
    std::vector<std::size_t> at(static_cast<std::size_t>(ranks) + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      to[i] = static_cast<std::uint32_t>(owner(i));
      ++at[to[i] + 1];
    }
    for (std::size_t r = 0; r < static_cast<std::size_t>(ranks); ++r) at[r + 1] += at[r];
    std::vector<std::size_t> fill(at.begin(), at.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order[fill[to[i]]++] = static_cast<std::uint32_t>(i);
    std::vector<std::uint32_t>().swap(to);
    auto packed = [&](std::size_t r) {
      std::vector<double> out((at[r + 1] - at[r]) * fields);
      for (std::size_t k = at[r]; k < at[r + 1]; ++k) pack(order[k], &out[(k - at[r]) * fields]);
      return out;
    };
#ifdef CLOGSIM_HAVE_MPI
    for (int r = 1; r < ranks; ++r) {
      const std::vector<double> out = packed(static_cast<std::size_t>(r));
      const long long count = static_cast<long long>(out.size());
      MPI_Send(&count, 1, MPI_LONG_LONG, r, 900, MPI_COMM_WORLD);
      for (std::size_t b = 0; b < out.size(); b += kPiece)
        MPI_Send(out.data() + b, static_cast<int>(std::min(kPiece, out.size() - b)), MPI_DOUBLE, r, 901,
                 MPI_COMM_WORLD);
    }
#endif
    mine = packed(0);
    return mine;
  }
#ifdef CLOGSIM_HAVE_MPI
  long long count = 0;
  MPI_Recv(&count, 1, MPI_LONG_LONG, 0, 900, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  mine.resize(static_cast<std::size_t>(count));
  for (std::size_t b = 0; b < mine.size(); b += kPiece)
    MPI_Recv(mine.data() + b, static_cast<int>(std::min(kPiece, mine.size() - b)), MPI_DOUBLE, 0, 901, MPI_COMM_WORLD,
             MPI_STATUS_IGNORE);
#endif
  return mine;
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

void injectedFailure(std::uint64_t step) {
  static const char* spec = std::getenv("CLOGSIM_FAIL_AT");
  if (!spec) return;
  int r = -1;
  unsigned long long s = 0;
  if (std::sscanf(spec, "%d:%llu", &r, &s) == 2 && r == rank() && s == step)
    throw std::runtime_error("failure injected by CLOGSIM_FAIL_AT=" + std::string(spec) + " at step " +
                             std::to_string(step));
}

std::string where() {
  if (!started) return "";
  return "rank " + std::to_string(rank()) + " of " + std::to_string(size());
}

}  // namespace clogsim::mpi
