#pragma once
// One MPI rank's share of the 3-D slot's solvent (solver: solvent/Srd3d.h),
// decomposed like the 2-D capillary in slabs along the flow direction y
// (SlabDecomposition.h) and, when the layout asks for it (RankLayout,
// run.decomposition), each slab again in slabs of layers along z: rank
// (ry, rz) of Py x Pz owns rows [ry Ly / Py, (ry + 1) Ly / Py) and layers
// [rz Nz / Pz, (rz + 1) Nz / Pz) of the SHIFTED collision grid (Nz its
// layers), every column x of them, so each collision cell is summed whole
// on one rank. A step, on every rank:
//   0. with spheres, their MD on this rank's near solvent (below);
//   1. stream its particles (bounce-back at the x and z walls, body force),
//      as one process does, but for the near ones the MD moved, and bin
//      those whose shifted cell it owns into exact cell sums
//      (SlotCollision.h) in the same pass;
//   2. migrate: a particle whose cell lies in another rank's rows goes to
//      the neighbour along y, then one whose cell lies in another rank's
//      layers to the neighbour along z (a diagonal move takes both hops),
//      and is binned on arrival (the exact sums do not care in which order);
//   3. mirror wall fill: the wall-cut cells of the solvent.wall_mirror_rows
//      rows beyond either edge of the slab, whose sums give the virtual
//      particles their reference velocity, come from the neighbours along y
//      (the reference lies along y, in the same column and layer, so the
//      layers need no halo);
//   4. per owned cell the rotation and thermostat of SlotCellRule (random
//      numbers keyed by the global cell), then every particle rotated
//      (the sums zeroed in the same pass);
//   5. every sort_interval steps its particles sorted by fixed cell.
// Since every sum is exact and every per-particle operation is the same
// arithmetic wherever the particle is, the state after N steps is bitwise the
// same on any number of ranks and threads, and equals one process with
// solvent.exact_sums and no sort (the ids keep the order of the outputs).
//
// Memory: a rank holds its particles (and their 32-bit ids) and the cell
// sums of its rows plus the halo rows; nobody builds the whole solvent at a
// new start (each rank makes the particles of its rows by id).
// Checkpoints are written by the ranks together into one file (parallel
// HDF5, as in 2-D: rank r writes the r-th block of ids, after one
// all-to-all), which any number of ranks can continue. What still passes
// through rank 0, O(whole slot): a restart (rank 0 reads the file and
// scatters it). The VTK fields are pieces: each rank sums its particles
// into its piece of the fixed grid plus a margin (its particles sit in the
// fixed cell of their shifted cell or the one below), folds the margins
// into their owners (along y, then z) and writes its piece; rank 0 writes
// the .pvti that names them (the fields' sums of a checkpoint are gathered
// onto rank 0, as the whole grid's arrays). The time series reduces four
// integers.
//
// Spheres are replicated, and their forces reduced: every rank holds every
// sphere and runs the MD (SphereDynamics) on its own near solvent. The
// 48-24 forces and the sub-cycling impulses on each sphere are exact
// fixed-point sums (core/ExactSum.h), added over the ranks by one
// MPI_Allreduce of 12 integers per sphere per MD step (and 6 at the start
// of the interval); with those sums every rank makes the same sphere
// update, the pair and wall forces included, bit for bit. A near particle
// does not stream afterwards; one the MD took into a neighbour's rows
// migrates with the streamed ones. What crosses the network grows with the
// number of spheres, not with the near solvent; what stays serial on every
// rank is the spheres' own MD (pair and wall forces, capture), O(spheres)
// per inner step. The limit: the allreduce, 96 B per sphere per MD step
// (10 MD steps and 6,000 spheres: 5.8 MB per collision step per rank), and
// that serial part, which does not shrink with more ranks.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "colloids/SphereDynamics.h"
#include "colloids/Spheres.h"
#include "core/PhaseClock.h"
#include "parallel/MpiWorld.h"
#include "parallel/SlabDecomposition.h"
#include "sim/Config.h"
#include "sim/SlotRun.h"
#include "solvent/SlotCollision.h"
#include "solvent/Srd3d.h"

namespace clogsim {

class DistributedSlot : public SlotStepper {
 public:
  static constexpr int kChunks = Srd3dSolvent::kChunks;  ///< the one-process solver's chunks

  /// A new run: every rank makes the spheres (insertSpheres) and the
  /// initial particles of its rows (initialParticle3 by id, moved out of
  /// the spheres by SolventRelocation3, the box's net momentum summed over
  /// every id in id order, then the clean duct flow when
  /// flow.initial_profile = "poiseuille"): the bits one process starts
  /// from. Collective only later.
  DistributedSlot(const Config& config, double g);
  /// A continued run at `step`: rank 0's saved particles (in id order; null
  /// on the other ranks) scattered over the ranks, and its spheres
  /// broadcast (collective).
  DistributedSlot(const Config& config, double g, const SolventParticles3* saved, const Spheres* spheres,
                  std::uint64_t step);

  /// Throws ConfigError when `config` cannot run over `ranks` ranks.
  static void checkDecomposition(const Config& config, int ranks);

  void step() override;
  std::uint64_t stepsDone() const override { return step_; }
  std::size_t particleCount() const override { return total_; }
  SlotFlow flow() override;
  /// Two or more ranks: this rank's piece of the fixed grid (fieldPiece)
  /// and one row and one layer around it along each split axis, where its
  /// particles may sit at a sample (the fixed row of a particle is its
  /// shifted row or the one below).
  SlotFieldRegion fieldRegion(const SlotBox& box) const override;
  void sampleFields(SlotFieldAverager& a) const override { a.sample(slot_, p_, true); }
  /// Two or more ranks: the margins folded into their owners, then every
  /// rank's piece (SlotFieldOutput::piece) and rank 0's file of them.
  void writeFields(SlotFieldAverager& a, const SlotFieldOutput& out, double mass) override;
  /// The margins folded, the pieces gathered into the whole grid's arrays on rank 0.
  NamedArrays savedFields(SlotFieldAverager& a) override;
  /// Rank 0's whole-grid sums checked there, and each rank's piece of them sent to it.
  void restoreFields(SlotFieldAverager& a, const NamedArrays* saved) override;
  /// The block of the fixed grid that rank (ry, rz)'s field piece covers:
  /// the fixed rows and layers whose shifted ones it owns.
  SlotFieldRegion fieldPiece(int ry, int rz) const;
  std::string writeCheckpoint(const SlotFieldOutput& out, const NamedArrays& acc) override {
    return out.collectiveCheckpoint(step_, idBlock(), spheres_, acc);
  }
  /// The ranks' particles swapped so that rank r holds the r-th block of ids
  /// (MPI_Alltoallv): what a collective checkpoint writes.
  SolventIdBlock idBlock() const;
  const Spheres& spheres() const override { return spheres_; }
  bool hasSpheres() const override { return md_ != nullptr; }
  bool writes() const override { return rank_ == 0; }
  int stopSignal() override;

  const SlabDecomposition& slabs() const { return slabs_; }
  const SlabDecomposition& layerSlabs() const { return layers_; }
  const RankLayout& layout() const { return layout_; }
  /// Wall time per phase of this rank's steps: (name, seconds).
  std::vector<std::pair<std::string, double>> phaseSeconds() const;
  /// Particles this rank sent to a neighbour, and the bytes and messages it sent point to point.
  std::uint64_t migrated() const { return migrated_; }
  std::uint64_t bytesSent() const { return bytes_; }
  std::uint64_t messagesSent() const { return messages_; }
  /// The spheres' force reductions (MPI_Allreduce): calls, bytes this rank put in, seconds.
  const mpi::CountedSum& forceSums() const { return forceSums_; }

 private:
  DistributedSlot(const Config& config, double g, int);  // the members both starts share
  /// The band index of cell (ix, iy, iz) (iy global, in the band; iz global, one of this rank's layers).
  std::size_t bandCell(int ix, int iy, int iz) const {
    int row = iy - band0_;  // iy and band0_ both in (-ly, ly)
    row += row < 0 ? ly_ : 0;
    row -= row >= ly_ ? ly_ : 0;
    return (static_cast<std::size_t>(iz - layerBegin_) * static_cast<std::size_t>(bandRows_) +
            static_cast<std::size_t>(row)) *
               static_cast<std::size_t>(ncx_) +
           static_cast<std::size_t>(ix);
  }
  bool ownsLayer(int iz) const { return iz >= layerBegin_ && iz < layerEnd_; }
  /// The rank at (row slab ry, layer slab rz).
  int rankAt(int ry, int rz) const { return ry * layout_.z + rz; }
  /// The owner of a particle at (x, y, z) before its first step here: its fixed row's and layer's.
  int startOwner(double y, double z) const;
  /// Sends particle records to this rank's lower and upper neighbours along
  /// y or z, and takes theirs: an arrival whose cell this rank owns is
  /// appended and binned, one bound for another layer slab is returned (as
  /// records, for the hop along z).
  std::vector<double> exchangeAlong(bool alongY, const std::vector<double>& toLower,
                                    const std::vector<double>& toUpper, const GridShift3& s);
  void append(const double* record);
  std::vector<double> sendTo(const std::vector<double>& out, int to, int from, int tag);
  void streamAndBin(const GridShift3& s);
  /// The sphere MD of this step on this rank's near solvent (marked in nearFlags_; they do not stream).
  void sphereMd();
  /// Bins particle i (appended, not streamed) into its cell of this step's grid; it must be this rank's.
  void binArrived(std::size_t i, const GridShift3& s);
  void migrate();
  void exchangeHalo();
  void cellRotations();
  void rotateAndZero();
  void sortLocal();
  /// Adds the margin rows and layers of `a` to the ranks that own them, and
  /// zeroes them here: exact sums, so the result does not depend on the order.
  void foldFieldMargins(SlotFieldAverager& a);
  std::vector<SlotFieldRegion> fieldPieces() const;
  SlotCellSums cellTotal(std::size_t c) const {
    SlotCellSums t = sums_[0][c];
    for (int k = 1; k < kChunks; ++k) t += sums_[k][c];
    return t;
  }

  Config config_;
  Slot slot_;
  SolventParams params_;
  double g_;
  std::uint64_t seed_;
  SlotCellRule rule_;
  RankLayout layout_;
  SlabDecomposition slabs_, layers_;  ///< rows along y over layout_.y, layers along z over layout_.z
  int rank_, size_;
  int ry_ = 0, rz_ = 0;                     ///< this rank's place in the layout
  int yLower_ = 0, yUpper_ = 0, zLower_ = 0, zUpper_ = 0;  ///< its neighbours (periodic)
  int layerBegin_ = 0, layerEnd_ = 0;       ///< its layers of the shifted grid
  int ly_, ncx_, ncz_;
  int rowBegin_, rowEnd_;  ///< this rank's rows of the shifted grid
  int halo_ = 0;           ///< rows of wall-cut sums taken from each neighbour (mirror fill)
  int band0_ = 0, bandRows_ = 0;  ///< the rows held: [band0_, band0_ + bandRows_) periodically
  std::uint64_t step_ = 0;
  std::size_t total_ = 0;
  SolventParticles3 p_;  ///< this rank's particles; p_.cell their band cell this step
  std::vector<std::uint32_t> id_;
  std::vector<SlotCellSums> sums_[kChunks];
  std::vector<SlotRotation> rot_;
  std::vector<std::uint32_t> leaving_[kChunks];
  std::vector<std::pair<int, int>> wallColumns_;  ///< (ix, iz) of the wall-cut columns
  std::unique_ptr<SphereDynamics> md_;
  Spheres spheres_;
  std::vector<std::uint8_t> nearFlags_;
  std::vector<std::uint32_t> nearIndex_;
  std::uint64_t migrated_ = 0, bytes_ = 0, messages_ = 0;
  mpi::CountedSum forceSums_;
  enum Phase : std::size_t { kSpheres, kStreamBin, kMigrate, kHalo, kCells, kRotate, kSort, kPhases };
  PhaseClock clock_{kPhases};
};

}  // namespace clogsim
