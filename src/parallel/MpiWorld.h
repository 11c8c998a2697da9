#pragma once
// The MPI world of a run, as the rest of clogsim needs to know it. clogsim is
// one binary: started by mpirun / srun (the launcher's environment says so)
// it initialises MPI and its ranks share the run (DistributedSolvent.h);
// started alone it never touches MPI and is the one-process program, even in
// a build with MPI. A build without MPI (CLOGSIM_MPI=OFF, or no MPI found)
// always sees one rank.
#include <string>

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
/// Whether this rank prints the error it met (rank 0, or the rank chosen by
/// firstFailingRank), so that a job prints each error once.
void setReporter(bool reporter);
bool reporter();

/// "rank 2 of 4" under MPI, "" otherwise.
std::string where();

}  // namespace clogsim::mpi
