#pragma once
// Time-averaged solvent fields on the unshifted grid of Lx x Ly unit cells
// (cell (i, j) covers [i, i+1) x [j, j+1)), for the VTK field series.
//
// Every sample adds, per cell, the particle count n, the momentum sums
// sum v, and the thermal part sum |v|^2 - |sum v|^2 / n with its n - 1
// degrees of freedom. Over the samples since the last reset:
//   velocity    u = sum v / sum n               (mass-weighted mean, a0/t0)
//   density     rho = sum n / (samples * 1 a0^2) (particles per a0^2)
//   temperature kT = m sum_thermal / (2 sum (n - 1))  (2-D: 2 components)
//   vorticity   w = du_y/dx - du_x/dy of the averaged u (central differences,
//               periodic along y, one-sided at walls), 1/t0
// Samples are summed over the fixed particle chunks of SrdCollision (one
// thread each) and the chunk sums added in chunk order: the averages are the
// same on any number of threads. With solvent.exact_sums (every MPI run) a
// sample's cell sums are exact integer moments (sim/SolventSums.h), the same
// on any number of MPI ranks too.
#include <cstdint>
#include <vector>

#include "sim/OutputHook.h"
#include "sim/State.h"

namespace clogsim {

struct CellFields {
  int nx = 0, ny = 0;               ///< cells along x and y
  int row0 = 0;                     ///< the first row's y (a slab of an MPI run; else 0)
  std::int64_t samples = 0;         ///< samples averaged
  std::vector<double> vx, vy;       ///< a0/t0
  std::vector<double> speed;        ///< |u|, a0/t0
  std::vector<double> density;      ///< particles per a0^2
  std::vector<double> temperature;  ///< kT (0 where a cell never held two particles)
  std::vector<double> vorticity;    ///< 1/t0
};

class FieldAverager {
 public:
  /// The whole grid, or (rows > 0) the rows [row0, row0 + rows) of it: an MPI
  /// rank's slab, which samples the moments its ranks reduced (State::sample).
  explicit FieldAverager(const Config& config, int row0 = 0, int rows = 0);
  void sample(const State& s);
  std::int64_t samples() const { return samples_; }
  /// The averages since the last reset (cell index i + nx * j). The
  /// vorticity's y difference at the first and last rows reads u_x of the
  /// rows beyond: `vxBelow` and `vxAbove` (a slab's neighbours' meanVxOfRow),
  /// or, when null, this grid's own last and first rows (the periodic y of the whole grid).
  CellFields average(const std::vector<double>* vxBelow = nullptr, const std::vector<double>* vxAbove = nullptr) const;
  /// The averaged u_x of the cells of row j of this grid (0 where no particle came).
  std::vector<double> meanVxOfRow(int j) const;
  int rows() const { return ny_; }
  void reset();
  /// Partial sums for a checkpoint, under `prefix`.
  void save(NamedArrays& out, const std::string& prefix) const;
  /// Restores save(); throws std::runtime_error if the arrays do not fit this grid.
  void restore(const NamedArrays& in, const std::string& prefix);

 private:
  /// Adds one sample's sums of cell c: count, sum v_x, sum v_y, sum v^2.
  void add(std::size_t c, double n, double vx, double vy, double v2);
  int nx_, ny_, row0_;
  bool periodicX_;
  double mass_;  ///< m
  std::int64_t samples_ = 0;
  std::vector<double> n_, px_, py_, thermal_, dof_;  // sums over samples
  struct ChunkSums {
    std::vector<double> n, vx, vy, v2;  // one sample's cell sums of one particle chunk (scratch)
  };
  std::vector<ChunkSums> chunks_;
};

}  // namespace clogsim
