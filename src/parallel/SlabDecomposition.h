#pragma once
// Slabs of the 2-D capillary along the flow direction y: rank r of P owns the
// rows [r Ly / P, (r + 1) Ly / P) of the SHIFTED collision grid, whatever the
// step's shift. A particle belongs to the rank that owns the row its
// collision cell is in, so every collision cell lies on one rank and is
// summed there whole; the shift moves the ownership with the grid, and the
// particles with it (DistributedSolvent.h).
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/Config.h"

namespace clogsim {

class SlabDecomposition {
 public:
  SlabDecomposition(int rows, int ranks) : rows_(rows), ranks_(ranks), owner_(static_cast<std::size_t>(rows)) {
    for (int r = 0; r < ranks; ++r)
      for (int row = begin(r); row < end(r); ++row) owner_[static_cast<std::size_t>(row)] = r;
  }
  int ranks() const { return ranks_; }
  int begin(int r) const { return static_cast<int>(static_cast<long long>(r) * rows_ / ranks_); }
  int end(int r) const { return begin(r + 1); }
  int rowsOf(int r) const { return end(r) - begin(r); }
  /// The thinnest slab, rows.
  int thinnest() const {
    int m = rows_;
    for (int r = 0; r < ranks_; ++r) m = rowsOf(r) < m ? rowsOf(r) : m;
    return m;
  }
  int ownerOfRow(int row) const { return owner_[static_cast<std::size_t>(row)]; }
  int left(int r) const { return (r + ranks_ - 1) % ranks_; }   ///< the slab below in y (periodic)
  int right(int r) const { return (r + 1) % ranks_; }           ///< the slab above in y (periodic)
  /// Of the two messages `toLeft` and `toRight` of slab r, the one to slab
  /// `owner`; throws std::runtime_error, naming particle `id` at `at` along
  /// `axis` ('y': rows, 'z': layers), when owner is no neighbour of r (it
  /// moved past them in one step).
  std::vector<double>& towards(int r, int owner, std::vector<double>& toLeft, std::vector<double>& toRight,
                               std::uint32_t id, double at, char axis = 'y') const {
    if (owner == left(r)) return toLeft;
    if (owner == right(r)) return toRight;
    throw std::runtime_error("solvent particle " + std::to_string(id) + " at " + std::string(1, axis) + " = " +
                             std::to_string(at) + " moved past the neighbouring slabs of slab " + std::to_string(r) +
                             " in one step (is the flow far too fast for the slabs of " + std::to_string(thinnest()) +
                             (axis == 'y' ? " rows?)" : " layers?)"));
  }

 private:
  int rows_, ranks_;
  std::vector<int> owner_;
};

/// Throws ConfigError unless `config` can run over `ranks` slabs: exact sums
/// on (the sums must not depend on the decomposition), every slab at least
/// max(2, halo) rows (a particle moves to a neighbour at most; the mirror
/// fill's `halo` rows come from the neighbour alone) and, when `bandMustFit`,
/// a slab and the halo rows on either side no longer than the box (a rank
/// holding them as distinct rows: the 3-D slot).
void checkSlabs(const Config& config, int ranks, int halo, bool bandMustFit);

/// An MPI run's ranks along y (slabs of rows) and along z (slabs of layers
/// within a row slab: the 3-D slot only). Rank r sits at (r / z, r % z).
struct RankLayout {
  int y = 1, z = 1;
  int ranks() const { return y * z; }
  std::string text() const { return std::to_string(y) + "x" + std::to_string(z); }
};

/// The layout of `ranks` ranks: run.decomposition when it is given (its
/// product must be `ranks`, z > 1 only when `slot`), else every rank along
/// y when the slabs allow it (checkSlabs), else, in the slot, the most ranks
/// along y that do, the rest along z. Every z slab needs at least 2 of the
/// `layers` cell layers. Throws ConfigError naming the problem when no
/// layout can run.
RankLayout chooseLayout(const Config& config, int ranks, int halo, bool slot, int layers);

}  // namespace clogsim
