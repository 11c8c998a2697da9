#pragma once
// Exact solvent sums for the outputs that read the solvent (the time series,
// the velocity profile, the VTK fields) when solvent.exact_sums is on, as it
// is in every MPI run.
//
// Each particle adds its count, v_x, v_y and v^2 to its strip across the
// channel (or its cell) as 64-bit integers, the velocities in the fixed point
// of the exact cell sums (units of 2^-32 a0/t0, rounded to nearest). Sums
// of integers do not depend on the order of the additions, so the moments of
// any split of the particles (threads, MPI ranks) add up to the same numbers:
// an MPI run's ranks each sum their own particles and the moments are reduced
// onto rank 0 (an integer MPI_SUM), which then writes the files one process
// writes, and no rank sends its particles for these outputs.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "solvent/SolventParticles.h"

namespace clogsim {

struct State;

/// Count, sum v_x, sum v_y and sum v^2 of some particles, the velocity sums
/// in units of 2^-32 a0/t0, each particle's value rounded to nearest (four
/// int64: reduced over MPI as 4 n integers).
struct ExactMoments {
  std::int64_t n = 0, vx = 0, vy = 0, v2 = 0;
  double sumVx() const;  ///< a0/t0
  double sumVy() const;  ///< a0/t0
  double sumV2() const;  ///< a0^2/t0^2
  ExactMoments& operator+=(const ExactMoments& o) {
    n += o.n, vx += o.vx, vy += o.vy, v2 += o.v2;
    return *this;
  }
};

/// Adds every particle of `p` to the strip of `strips.size()` strips of `width`
/// across x that holds it (x clamped into the strips).
void addStripMoments(const SolventParticles& p, double width, std::span<ExactMoments> strips);

/// Adds every particle of `p` to its unit cell (i, j) of an lx-wide grid of
/// cells.size() / lx rows that starts at row `row0` of a periodic ly rows
/// (cell (i, j - row0 mod ly)); x = lx (a particle on the wall) joins the
/// last column. Throws std::logic_error for a particle outside the rows.
void addCellMoments(const SolventParticles& p, int lx, int ly, int row0, std::vector<ExactMoments>& cells);

/// One step's moments, reduced over the ranks of an MPI run: what its ranks
/// read in place of the particles (State::sample): the strips on rank 0,
/// the cells of its slab's rows on each rank. An empty vector: not measured
/// at this step.
struct SolventSample {
  std::uint64_t step = 0;
  std::vector<ExactMoments> flowStrips;     ///< unit strips across the channel (measureFlow)
  std::vector<ExactMoments> profileStrips;  ///< output.profile_bins strips (VelocityProfile)
  std::vector<ExactMoments> cells;          ///< unshifted cells of rows from cellRow0 (FieldAverager): a rank's slab
  int cellRow0 = 0;
  std::vector<ExactMoments> gridCells;      ///< every cell, on rank 0 (the frames' and Catalyst's fields)
};

/// The moments of the state's solvent in `bins` strips of `width`: the
/// reduced ones of `s.sample` (`fromSample`, which must hold them for this
/// step), or summed over `s.solvent`. Throws std::logic_error when an MPI
/// run's rank 0 asks for moments its ranks did not reduce at this step.
std::vector<ExactMoments> stripMoments(const State& s, int bins, double width,
                                       std::vector<ExactMoments> SolventSample::*fromSample);
/// The moments of the unit cells of rows [row0, row0 + rows) (index
/// i + lx (j - row0)), likewise: the reduced ones when `s.sample` holds
/// these rows (or the whole grid), else (the whole grid only) summed over `s.solvent`.
std::vector<ExactMoments> cellMoments(const State& s, int row0, int rows);

}  // namespace clogsim
