#pragma once
// The MPI world of a run, as the rest of clogsim needs to know it. clogsim is
// one binary: started by mpirun / srun (the launcher's environment says so)
// it initialises MPI and its ranks share the run (DistributedSolvent.h);
// started alone it never touches MPI and is the one-process program, even in
// a build with MPI. A build without MPI (CLOGSIM_MPI=OFF, or no MPI found)
// always sees one rank.
#include <cstdint>
#include <cstddef>
#include <cstring>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace clogsim::mpi {

/// Whether a launcher (mpirun, mpiexec, srun) started this process.
bool launched();
/// MPI_Init when launched (and built with MPI); call once, first thing.
void init(int& argc, char**& argv);
/// MPI_Finalize if init() started MPI.
void finalize();
/// Whether this process runs under MPI (launched, built with MPI, initialised).
bool active();
int rank();
int size();
/// Ranks of this job on this machine (for the threads per rank).
int localSize();
/// Ends every rank of the job with `code` (MPI_Abort), after the caller
/// printed why. Plain exit without MPI.
[[noreturn]] void abortAll(int code);

/// While true, an error on one rank must stop all of them (the ranks are in
/// the run's collective steps, where the others would wait for ever); before,
/// every rank meets the same error (a bad config) and exits by itself.
void setRunning(bool running);
bool running();

/// The lowest rank with `failed` true, or -1 when none: every rank calls it
/// after its checks, so that none starts (or writes) before all passed.
int firstFailingRank(bool failed);
/// `value` of rank `root`, on every rank.
int broadcast(int value, int root);
/// Rank 0's bytes (a string, or an array of trivially copyable values), on
/// every rank: what the others need of the state rank 0 read.
void broadcastBytes(std::string& bytes);
template <class T>
void broadcastArray(std::vector<T>& v) {
  std::string bytes(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  broadcastBytes(bytes);
  v.resize(bytes.size() / sizeof(T));
  std::memcpy(v.data(), bytes.data(), bytes.size());
}
/// After a collective step that may have failed on some ranks (`error`
/// non-empty there): returns when it failed nowhere; else the lowest failing
/// rank throws IoError(error) and, in a run (running()), the others wait for
/// that error to end the job, so that the job prints one line; outside a
/// run they throw IoError(elsewhere).
void failTogether(const std::string& error, const std::string& elsewhere);
/// Sends `bytes` bytes from `toLeft` to rank `left` and from `toRight` to
/// rank `right`, and receives as many from each into `fromLeft` and
/// `fromRight` (collective over the ring of neighbours; left == right when
/// there are two ranks).
void exchangeWithNeighbours(const void* toLeft, const void* toRight, void* fromLeft, void* fromRight,
                            std::size_t bytes, int left, int right);
/// `count` values of `size` bytes from every rank, one rank's after the
/// other in rank order, into rank 0's `out` (resized there); collective.
void gatherBytesToRoot(const void* mine, std::size_t count, std::size_t size, std::string& out);
/// Every rank's `mine`, one after the other in rank order, on rank 0 (empty
/// elsewhere; `mine` itself without MPI); collective.
template <class T>
std::vector<T> gatherToRoot(const std::vector<T>& mine) {
  std::string bytes;
  gatherBytesToRoot(mine.data(), mine.size(), sizeof(T), bytes);
  std::vector<T> out(bytes.size() / sizeof(T));
  std::memcpy(out.data(), bytes.data(), bytes.size());
  return out;
}
/// Sends `bytes` bytes at `out` to rank `to` and receives what rank `from`
/// sends this way (its size first, then its bytes), with message tags `tag`
/// and `tag + 1`; returns the bytes received. Without MPI, `out` itself.
std::string sendReceiveBytes(const void* out, std::size_t bytes, int to, int from, int tag);
template <class T>
std::vector<T> sendReceive(const std::vector<T>& out, int to, int from, int tag) {
  const std::string in = sendReceiveBytes(out.data(), out.size() * sizeof(T), to, from, tag);
  std::vector<T> values(in.size() / sizeof(T));
  std::memcpy(values.data(), in.data(), in.size());
  return values;
}
/// Every rank sends `sendCounts[r]` of its `out` (laid out by destination
/// rank, in rank order) to rank r (MPI_Alltoallv); returns what it receives,
/// by sender rank. Without MPI, `out` itself.
std::vector<double> allToAll(const std::vector<double>& out, const std::vector<int>& sendCounts);
/// Rank 0's `values` become the element-wise sums over every rank's (the
/// others' are left as they were); collective. Sums of doubles that are
/// multiples of 2^-32 below 2^21 are exact, so their order does not matter.
void sumToRoot(std::vector<double>& values);
void sumToRoot(std::vector<std::int64_t>& values);
/// Every rank's n `values` become the element-wise sums over every rank's
/// (MPI_Allreduce in place); collective. Integer sums: exact in any order.
void sumOverRanks(std::int64_t* values, std::size_t n);
/// sumOverRanks, counted: the calls, the bytes this rank put in, and the
/// wall time they took (waiting for the slowest rank included). The
/// colloids' force sums go through one (ColloidDynamics, SphereDynamics).
struct CountedSum {
  std::uint64_t calls = 0, bytes = 0;
  double seconds = 0.0;
  void operator()(std::int64_t* values, std::size_t n);
};
/// The largest of every rank's `value`, on every rank.
int maxOverRanks(int value);
/// Rank r's `counts[r]` values of rank 0's `all` (laid out in rank order);
/// `counts` on every rank, `all` read on rank 0 only; collective.
std::vector<double> scatterFromRoot(const std::vector<double>& all, const std::vector<int>& counts);
/// Rank 0's n records of `fields` doubles each (pack(i, out) writes record
/// i) sent to their ranks owner(i), one rank's at a time: besides its own,
/// rank 0 holds one rank's records and 8 bytes per record, never all of
/// them packed. Every rank returns its records in rank 0's order.
/// Collective; n, owner and pack are used on rank 0 only.
std::vector<double> scatterRecords(std::size_t n, std::size_t fields, const std::function<int(std::size_t)>& owner,
                                   const std::function<void(std::size_t, double*)>& pack);
/// Peak resident memory so far (bytes): rank 0's, and the largest of the
/// other ranks' (0 on one rank); collective.
std::pair<long long, long long> peakMemory();
/// Whether this rank prints the error it met (rank 0, or the rank chosen by
/// firstFailingRank), so that a job prints each error once.
void setReporter(bool reporter);
bool reporter();

/// CLOGSIM_FAIL_AT=R:S makes rank R throw std::runtime_error before step S:
/// how the tests check that an error on one rank stops the whole job with
/// its message. Called by the ranks' steppers at the start of each step.
void injectedFailure(std::uint64_t step);

/// "rank 2 of 4" under MPI, "" otherwise.
std::string where();

}  // namespace clogsim::mpi
