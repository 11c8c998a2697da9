#pragma once
// One MPI rank's share of a 2-D capillary (walls or not, colloids or not),
// its solvent decomposed in slabs along y (SlabDecomposition.h); the
// colloids are replicated: every rank holds all of them and makes the same
// colloid update. A new run starts with every rank building its own slab of the initial
// state; a restart with rank 0, which alone reads the checkpoint, scattering
// the slabs' particles. A step, on every rank:
//   1. stream its particles (bounce-back, body force), as on one process,
//      and bin those that stay into exact cell sums (SrdCollision) in the
//      same pass;
//   2. migrate: a particle whose collision cell in this step's shifted grid
//      lies in another rank's rows goes there (always a neighbour) and is
//      binned on arrival;
//   with colloids, before 2: every rank runs the colloid MD
//   (ColloidDynamics) on its own near solvent (which did not stream in 1);
//   the colloid-solvent forces and the sub-cycling corrections on each disc
//   are exact sums (core/ExactSum.h), added over the ranks by one
//   MPI_Allreduce of 8 integers per disc per MD step, so every rank makes
//   the same disc update; the near particles are then binned where the MD
//   left them, or migrate. The limit: the discs' own MD (pairs, walls,
//   capture) is serial on every rank, and the reduction is O(discs) per MD
//   step whatever the number of ranks;
//   3. (the sums are exact: the order of the binning does not matter);
//   4. mirror wall fill: the wall cells' sums of the few rows next to the
//      slab come from the neighbours (the halo), so that each rank forms the
//      same reference velocities as one process would;
//   5. rotate per cell (random numbers keyed by the global cell) and sort
//      the particles locally every sort_interval steps.
// After the step's outputs the ranks vote whether to stop (voteStop: a
// signal on any rank, or rank 0's outputs settled).
// Because the sums are exact and every per-particle operation is the same
// arithmetic wherever the particle is, the state after N steps is bitwise
// the same on any number of ranks (and threads), and equals a one-process
// run with solvent.exact_sums and no sort (whose storage order is the ids').
//
// Outputs: on the steps the time series, the velocity profile or the VTK
// fields read the solvent (sim/OutputSchedule.h), every rank sums the exact
// moments of its own particles (sim/SolventSums.h): per strip across the
// channel, reduced onto rank 0 (MPI_Reduce), whose run loop writes the time
// series and the profile as one process does; and per unshifted cell of
// its slab's rows and of the row on either side that its particles may
// reach, whose two edge rows go to the neighbours that own them, so that
// each rank holds the exact moments of its own rows, from which it writes
// its piece of the VTK fields (vtkio/VtkFieldWriter.h). They reach the
// outputs as State::sample; no particle moves for these outputs. The in-run
// frames and Catalyst, which draw the whole grid's fields on rank 0, get
// the ranks' cell rows gathered there (gridCells), on their steps only.
// Checkpoints are not gathered either:
// every rank writes its own particles and ids into the one file
// (CollectiveCheckpointer, parallel HDF5).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "colloids/ColloidDynamics.h"
#include "core/PhaseClock.h"
#include "parallel/MpiWorld.h"
#include "parallel/SlabDecomposition.h"
#include "sim/Config.h"
#include "sim/SolventSums.h"
#include "sim/Stepper.h"
#include "solvent/CellList.h"
#include "solvent/SrdCollision.h"

namespace clogsim {

/// What a rank sent in one run, for the scaling figures.
struct ExchangeCounts {
  std::uint64_t steps = 0;
  std::uint64_t messages = 0;      ///< point-to-point messages sent (counts and data)
  std::uint64_t bytes = 0;         ///< bytes sent point to point
  std::uint64_t migrated = 0;      ///< particles sent to a neighbour
  mpi::CountedSum colloidSums;     ///< the colloids' force reductions (MPI_Allreduce)
  double seconds = 0.0;            ///< wall time in the exchanges (migration, halo, stop vote)
  double gatherSeconds = 0.0;      ///< wall time in the outputs' reductions and gathers
};

class DistributedSolvent : public Stepper {
 public:
  /// `whole`: the run's whole state at its start (initial or restored), on
  /// rank 0 only (null on the others): rank 0 scatters the slabs' particles
  /// and broadcasts the step and the colloids, so that no other rank holds
  /// (or builds, or reads) the whole solvent. Collective. Throws ConfigError
  /// if the decomposition cannot hold (slabs too thin).
  /// `catalyst`: rank 0 runs Catalyst scripts (their steps join the whole-grid gathers).
  DistributedSolvent(const Config& config, const State* whole, bool catalyst = false);
  /// A new run: every rank builds its own slab of the initial state
  /// (InitialSolvent: the particles of its rows, the same bits as
  /// makeInitialState's) and the discs; nobody holds the whole solvent.
  /// Collective only through what follows (call startOutputs next).
  struct FreshStart {};
  DistributedSolvent(const Config& config, FreshStart, bool catalyst = false);
  /// The moments the outputs read at the start step (the time series' first
  /// row), into `s.sample`, as after a step; collective. A new run's rank 0
  /// has no particles to measure them on.
  void startOutputs(State& s) { reduceOutputs(s); }
  /// The step the run starts from (rank 0's state's).
  std::uint64_t startStep() const { return startStep_; }

  /// One step of this rank's share; on the steps an output reads the
  /// solvent, rank 0's `s.sample` receives the moments reduced over the ranks
  /// and, on the frames' and Catalyst's steps, `s.solvent` every particle
  /// (other ranks' `s` only counts steps).
  void step(State& s) override;
  /// The vote of every rank (MPI_Allreduce): rank 0's outputs may settle.
  StopVote voteStop(bool settled) override;

  /// Throws ConfigError when `config` cannot be decomposed over `ranks`.
  static void checkDecomposition(const Config& config, int ranks);
  /// Rows of wall-cell sums exchanged on each side (the mirror fill's reach).
  static int haloRows(const Config& config);

  std::size_t localParticles() const { return p_.size(); }
  /// What this rank sent, and the time it spent exchanging (from its phase clock).
  ExchangeCounts exchanges() const;
  const SlabDecomposition& slabs() const { return slabs_; }
  /// This rank's wall time per phase of the step, in step order: (name, seconds).
  std::vector<std::pair<std::string, double>> phaseSeconds() const override;
  const ColloidDynamics* colloidDynamics() const override { return md_.get(); }
  /// The ranks' particles swapped so that rank r holds the r-th block of
  /// global ids (collective, MPI_Alltoallv), and the colloids (the same on
  /// every rank): what a collective checkpoint writes.
  SolventIdBlock idBlock() const;
  const Colloids& colloids() const { return colloids_; }
  /// Steps between gathers of the whole grid's cell sums to rank 0 (frames, Catalyst); 0: never.
  std::int64_t gridInterval() const { return gridEvery_; }
  /// Every particle into rank 0's `s.solvent`, in id order (collective): for
  /// tests and tools, never in a run.
  void gather(State& s);

 private:
  /// This rank's cells of the shifted grid, [first, last): its rows, whole.
  std::pair<std::uint32_t, std::uint32_t> ownedCells() const;
  /// Appends particle i (x, y, vx, vy, id) to a message.
  void pack(std::size_t i, std::vector<double>& out) const;
  void scatterSolvent(const SolventParticles* whole);
  /// Every rank sends particle i of `from` (global id (*ids)[i], or i when
  /// ids is null) to rank dest(i) (MPI_Alltoallv); returns the records
  /// (x, y, vx, vy, id) this rank receives, by sender rank, each sender's in its order.
  std::vector<double> sendRecords(const SolventParticles& from, const std::vector<std::uint32_t>* ids,
                                  const std::function<int(std::size_t)>& dest) const;
  void streamAndBin(const GridShift& shift);
  void colloidMd(std::uint64_t step);
  void migrate(const GridShift& shift);
  void exchangeWallHalo();
  void collide(std::uint64_t step);
  /// The members and checks both starts share.
  struct Shared {};
  DistributedSolvent(const Config& config, bool catalyst, Shared);
  /// The moments the outputs of step s.step read, reduced onto rank 0's s.sample (collective).
  void reduceOutputs(State& s);
  /// The exact moments of the unshifted cells of this rank's slab rows: its
  /// own particles' and those of its neighbours' that lie in its edge rows
  /// (one row sent each way); the whole grid on one rank.
  std::vector<ExactMoments> reduceCells() const;

  Config config_;
  double g_;
  Channel channel_;
  CellList cells_;
  SrdCollision collision_;
  SlabDecomposition slabs_;
  int rank_, size_;
  int halo_ = 0;  ///< rows of wall-cell sums exchanged on each side (mirror fill), 0 without
  SolventParticles p_;
  std::vector<std::uint32_t> id_;
  std::size_t total_;
  std::uint64_t startStep_ = 0;
  std::int64_t gridEvery_;
  ExchangeCounts counts_;  ///< messages, bytes, migrants (the seconds come from clock_)
  std::vector<std::size_t> haloCells_;  ///< cells set from the neighbours this step
  std::vector<std::uint32_t> leaving_[SrdCollision::kChunks];  ///< this step's leavers, per chunk, ascending
  // Colloids (replicated on every rank) and this rank's near solvent of this step.
  std::unique_ptr<ColloidDynamics> md_;
  Colloids colloids_;
  std::vector<std::uint32_t> near_[SrdCollision::kChunks];  ///< this rank's near solvent, per chunk, ascending
  std::vector<std::uint32_t> nearLocal_;                     ///< the same in one list
  enum Phase : std::size_t { kStreamBin, kColloids, kMigrate, kHalo, kCollide, kSort, kVote, kGather, kPhases };
  PhaseClock clock_{kPhases};
};

/// The steps between gathers of the whole grid's cell sums to rank 0: the
/// gcd of the intervals of the outputs that average the whole grid's fields
/// there (in-run frames, and Catalyst when `catalyst`, with their field
/// samples); 0 when none does.
std::int64_t gridGatherInterval(const Config& config, bool catalyst = false);

}  // namespace clogsim
