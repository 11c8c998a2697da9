#pragma once
// A run of the 3-D slot (its solvent, solvent/Srd3d.h, and its spheres when
// colloids are on, sim/SlotSystem.h) into a run folder:
//   config.toml       the resolved config (written by the caller: io/ is above sim/)
//   timeseries.csv    every output.interval steps: time, mean flow velocity
//                     along y, its clean-duct value, kinetic temperature; with
//                     spheres, their deposits (deposits/SphereDeposits.h)
//   coverage.csv      with spheres, every output.interval steps the fraction
//                     of each walled side shadowed by spheres, per segment
//   spheres.pvd       with spheres, every output.vtk_interval steps their
//   spheres/*.vtu     positions and states (vtkio/VtkSphereWriter.h)
//   fields.pvd        every output.vtk_interval steps (0: none) a 3-D field
//   fields/*.vti      of Lx x Ly x Lz cells (SlotFields, written by the
//                     output hook the caller passes, vtkio/VtkSlotWriter.h;
//                     an MPI run: a .pvti of the ranks' pieces)
//   summary.txt       the run's speed and its mean velocity against the series
//   checkpoints/      every output.checkpoint_interval steps, at the end and on
//                     SIGINT / SIGTERM (written by the caller's callback:
//                     io/Checkpoint.h): the particles, the step and the
//                     partial sums, so that a restart ends bitwise equal to a
//                     straight run.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "deposits/SphereDeposits.h"
#include "sim/Config.h"
#include "sim/OutputHook.h"
#include "sim/SolventSums.h"
#include "sim/State.h"
#include "sim/SlotSystem.h"
#include "solvent/Srd3d.h"

namespace clogsim {

/// Cell averages of the slot's solvent on the fixed grid over `samples`
/// samples: the whole grid, or (an MPI rank's piece) the block of rows
/// [row0, row0 + ny) and layers [layer0, layer0 + nz); cell index
/// (iz * ny + iy) * nx + ix within it.
struct SlotFields {
  int nx = 0, ny = 0, nz = 0;
  int row0 = 0, layer0 = 0;
  std::int64_t samples = 0;
  std::vector<double> vx, vy, vz, speed, density, temperature;  ///< a0/t0, a0/t0, 1/a0^3, kT
};

/// A block of the fixed grid, every column x of it: rows [row0, row0 + rows)
/// and layers [layer0, layer0 + layers), each taken periodically (row -1 is
/// row Ly - 1). A block may reach past a z wall: those layers hold nothing.
struct SlotFieldRegion {
  int row0 = 0, rows = 0, layer0 = 0, layers = 0;
  static SlotFieldRegion whole(const SlotBox& box) { return {0, box.ly, 0, box.lz}; }
};

/// Arrays of one value per cell of a region of the slot's fixed grid (cell
/// (layer * rows + row) * Lx + ix), and blocks of them.
class SlotFieldBlocks {
 public:
  SlotFieldBlocks(const SlotBox& box, const SlotFieldRegion& region);
  const SlotFieldRegion& region() const { return region_; }
  std::size_t cells() const { return static_cast<std::size_t>(box_.lx) * region_.rows * region_.layers; }
  /// The region's cell of column ix, row iy and layer iz of the grid (taken
  /// periodically, so that row -1 is row Ly - 1); std::logic_error outside it.
  std::size_t cellOf(int ix, int iy, int iz) const;
  /// The values of `a` (one per cell of the region) in the block `part` of
  /// it, in the block's own cell order; put() writes them back.
  std::vector<double> take(const std::vector<double>& a, const SlotFieldRegion& part) const;
  void put(std::vector<double>& a, const SlotFieldRegion& part, const std::vector<double>& values) const;

 private:
  SlotBox box_;
  SlotFieldRegion region_;
};

/// Sums per cell, sampled every output.field_sample_interval steps, over a
/// region of the fixed grid: the whole grid (one process), or an MPI rank's
/// piece with a margin around it for its particles that sit, at a sample, in
/// a neighbour's cells (parallel/DistributedSlot.h folds the margins into
/// their owners before a file or a checkpoint).
class SlotFieldAverager {
 public:
  explicit SlotFieldAverager(const SlotBox& box) : SlotFieldAverager(box, SlotFieldRegion::whole(box)) {}
  SlotFieldAverager(const SlotBox& box, const SlotFieldRegion& region);
  void sample(const Srd3dSolvent& srd) { sample(srd.slot(), srd.particles(), srd.params().exactSums); }
  /// Adds `p` (some or all of the slot's particles, every one inside the
  /// region; std::logic_error if not); `exact`: each velocity and v^2
  /// rounded to the fixed point of the exact sums (SlotCollision.h), so that
  /// the sums do not depend on the order or the split of the particles.
  void sample(const Slot& slot, const SolventParticles3& p, bool exact);
  /// Applies f to each of its sum arrays, in a fixed order (the names of save()).
  template <class F>
  void forEachSum(F&& f) {
    for (auto* a : {&n_, &px_, &py_, &pz_, &v2_}) f(*a);
  }
  static constexpr const char* kSumNames[5] = {"slot_fields.n", "slot_fields.px", "slot_fields.py",
                                                "slot_fields.pz", "slot_fields.v2"};
  const SlotFieldRegion& region() const { return blocks_.region(); }
  /// The layout of its sum arrays.
  const SlotFieldBlocks& blocks() const { return blocks_; }
  /// The averages over `part` (a block inside the region; null: the region).
  SlotFields average(double mass, const SlotFieldRegion* part = nullptr) const;
  void reset();
  std::int64_t samples() const { return samples_; }
  void setSamples(std::int64_t samples) { samples_ = samples; }
  /// Partial sums for a checkpoint (the whole grid's: one process's);
  /// restore() throws std::runtime_error if they do not fit.
  void save(NamedArrays& out) const;
  void restore(const NamedArrays& in);
  /// What keeps `in` from being a checkpoint's sums of the whole `box` (empty: nothing).
  static std::string savedProblem(const NamedArrays& in, const SlotBox& box);

 private:
  SlotBox box_;
  SlotFieldBlocks blocks_;
  std::vector<double> n_, px_, py_, pz_, v2_;
  std::int64_t samples_ = 0;
};

/// The exact moments (count, sums of v_y and v^2 in 2^-32 units) of `p`:
/// the same for any order or split of the particles.
ExactMoments slotMoments(const SolventParticles3& p);

/// The mean velocity along y and the kinetic temperature about it of the whole solvent.
struct SlotFlow {
  double meanVy = 0.0, kT = 0.0;
};
/// ... from exact moments (solvent.exact_sums, every MPI run).
SlotFlow slotFlowOf(const ExactMoments& m, double mass);

/// Runs config.run.steps steps into `dir` (prepared by the caller: empty of a
/// run). `writeFields(fields, step, time, path)` writes one field file;
/// `fieldPath(step)` names it and `listed(step, path)` adds it to the index.
struct SlotFieldOutput {
  std::function<void(const SlotFields&, std::uint64_t step, const std::string& path)> write;
  std::function<std::string(std::uint64_t step)> path;
  std::function<void(std::uint64_t step)> listed;
  /// An MPI run's: this rank's piece of the field file of `step`
  /// (fields.row0 and layer0 place it; throws IoError), and, on rank 0
  /// once every piece is there, the file that names them all (`pieces`, in
  /// rank order), which it lists.
  std::function<void(const SlotFields&, std::uint64_t step, int rank)> piece;
  std::function<void(std::uint64_t step, const std::vector<SlotFieldRegion>& pieces)> pieces;
  /// Writes the spheres' file of `step` and lists it (with colloids on).
  std::function<void(const Spheres&, const SphereDepositSummary&, std::uint64_t step)> spheres;
  /// Writes a checkpoint of the solvent, the spheres and the partial sums at `step`; returns its path.
  std::function<std::string(std::uint64_t step, const SolventParticles3&, const Spheres&, const NamedArrays&)>
      checkpoint;
  /// An MPI run's: every rank's block of ids written into one file together
  /// (the sums: rank 0's, empty on the others); returns its path. Collective.
  std::function<std::string(std::uint64_t step, const SolventIdBlock&, const Spheres&, const NamedArrays&)>
      collectiveCheckpoint;
};
/// What the 3-D run loop (runSlotLoop) steps and reads: one process's slot
/// (its SlotSystem) or an MPI rank's slab of it (parallel/DistributedSlot.h).
/// Every rank calls the same members at the same steps (the collective
/// ones meet there); only the one that writes() writes files.
class SlotStepper {
 public:
  virtual ~SlotStepper() = default;
  virtual void step() = 0;
  virtual std::uint64_t stepsDone() const = 0;
  /// Solvent particles in the whole slot.
  virtual std::size_t particleCount() const = 0;
  /// The whole solvent's flow, on the writer (collective).
  virtual SlotFlow flow() = 0;
  /// The block of the fixed grid whose field sums this process keeps.
  virtual SlotFieldRegion fieldRegion(const SlotBox& box) const { return SlotFieldRegion::whole(box); }
  /// Adds this process's particles to `a`.
  virtual void sampleFields(SlotFieldAverager& a) const = 0;
  /// Writes the field file of this step from the sums `a` through `out` and
  /// lists it (collective; `a` is reset by the caller).
  virtual void writeFields(SlotFieldAverager& a, const SlotFieldOutput& out, double mass);
  /// The sums of `a` for a checkpoint as the whole grid's arrays, on the
  /// writer (empty elsewhere; collective).
  virtual NamedArrays savedFields(SlotFieldAverager& a);
  /// Puts the writer's `saved` (the whole grid's sums; null elsewhere) into
  /// `a` (collective); throws std::runtime_error if they do not fit.
  virtual void restoreFields(SlotFieldAverager& a, const NamedArrays* saved);
  /// Writes a checkpoint through `out` with the sums `acc` (the writer's;
  /// empty elsewhere) and returns its path (collective).
  virtual std::string writeCheckpoint(const SlotFieldOutput& out, const NamedArrays& acc) = 0;
  virtual const Spheres& spheres() const = 0;
  virtual bool hasSpheres() const = 0;
  /// Whether this process writes the run's files.
  virtual bool writes() const { return true; }
  /// A signal that stops the run (0: none), the same on every rank (collective).
  virtual int stopSignal();
};

/// The analytic 3-D SRD kinematic viscosity of `solvent` (random shift),
/// a0^2/t0: the one value every caller uses (compiled once: its bits do not
/// depend on the caller's floating-point contraction).
double analyticNu3d(const SolventParams& solvent);

/// The slot of a 3-D config (box.lz > 0).
SlotBox slotBoxOf(const Config& c);
/// Its body force: flow.body_force as stated, or the one that gives the clean
/// slot flow.mean_velocity (or the mean velocity v = Pe D / R of flow.peclet
/// with flow.colloid_diffusion) with the analytic 3-D viscosity. Throws
/// ConfigError for a mean velocity without walls.
double slotBodyForce(const Config& c);

struct SlotRunResult {
  std::int64_t steps = 0;
  double seconds = 0.0;
  /// a0/t0: the mean of the time-series rows after run.warmup (default: the
  /// second half), and the clean slot's series solution.
  double meanVelocity = 0.0, cleanMeanVelocity = 0.0;
  std::int64_t averagedRows = 0;
  std::size_t spheres = 0;
  SphereDepositSummary deposits;  ///< of the spheres at the last time-series row
  int stoppedBySignal = 0;
  std::string lastCheckpoint;
};

/// A continuation: the saved particles and spheres, their step and the partial sums.
struct SlotResume {
  SolventParticles3 particles;
  Spheres spheres;
  std::uint64_t step = 0;
  NamedArrays accumulators;
};

/// `resume` null: a new run; else its continuation (the time series keeps its
/// rows up to the saved step).
SlotRunResult runSlot(const Config& c, const std::string& dir, const SlotFieldOutput& out, bool progress,
                      const SlotResume* resume = nullptr);
/// The run loop over `sys`, which holds the start state (new, or the
/// resumed one at resume->step). On the processes that do not write, `out`
/// is not called and `resume` (its step and sums) may be null for a continued run
/// only when `continued` says so.
SlotRunResult runSlotLoop(const Config& c, const std::string& dir, const SlotFieldOutput& out, bool progress,
                          SlotStepper& sys, const SlotResume* resume, bool continued);

}  // namespace clogsim
