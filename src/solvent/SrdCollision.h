#pragma once
// The SRD collision step (Malevanets-Kapral), on the randomly shifted grid:
// in every cell with centre-of-mass velocity u, each velocity is rotated
// relative to u by +alpha or -alpha (sign random per cell and step):
//   v_i' = u + s R(+-alpha) (v_i - u).
// s = 1 without thermostat. With the Maxwell-Boltzmann scaling thermostat
// (Huang et al. 2010) the cell's relative kinetic energy E is rescaled to a
// draw E' from its canonical distribution, a Gamma of shape d(n-1)/2 with
// scale kT, so s = sqrt(E'/E); momentum is untouched. In a wall-cut cell the
// virtual particles take part in u; the real particles' relative energy about
// that u has n (1 - 1/(n + n_virtual)) d/2 degrees of freedom on average and
// is drawn accordingly.
//
// Determinism: particles are binned in a fixed number of contiguous chunks
// (kChunks, independent of the thread count), each into its own cell sums,
// which are then added in chunk order. The floating-point result is the same
// on any number of threads.
//
// Exact sums (SolventParams::exactSums): each velocity, and v^2, is rounded
// to a multiple of 2^-32 (its fixed point, a 64-bit integer) before it is
// added; a double holds every such sum below 2^21 exactly, so a cell's sums
// are exact and the same in any order of its particles, on any thread or MPI
// rank (the same numbers as 64-bit integer sums would give, which is how
// they were kept until 2026-12-24, in a second array per cell: the doubles
// cost less). The rounding is below 1e-9 a0/t0 per particle, and only the
// sums see it (each particle keeps its own velocity).
//
// Memory: a cell holds kChunks slots of four doubles. Chunk 0's slot holds
// the cell's sums while particles are binned and its rotation from
// computeRotations() until endCollision() zeroes it, so the rotations need
// no array of their own (32 bytes per cell less: 6.5 per particle at 5 per
// cell).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "core/Random.h"
#include "solvent/CellList.h"
#include "solvent/SolventParams.h"
#include "solvent/SolventParticles.h"
#include "solvent/WallFiller.h"

namespace clogsim {

class SrdCollision {
 public:
  static constexpr int kChunks = 2;
  /// A cell's exact sums: count, momentum / m and sum of v^2, in units of 2^-32.
  struct ExactSums {
    std::int64_t w[4];
  };
  static constexpr double kFixedUnit = 4294967296.0;  ///< 2^32: fixed-point units per a0/t0
  static constexpr double kRoundingShift = 6755399441055744.0;  ///< 1.5 2^52
  /// v in fixed point, rounded to nearest (ties to even) by one addition
  /// that a vector unit does: for |v| 2^32 < 2^51 the low bits of
  /// v 2^32 + 1.5 2^52 are the integer. Valid for |v| < 2^19 a0/t0.
  static std::int64_t fastFixed(double v) {
    const double d = v * kFixedUnit + kRoundingShift;
    return std::bit_cast<std::int64_t>(d) - 0x4338000000000000LL;
  }
  /// fromFixed(fastFixed(v)) in floating point alone, bit for bit: the
  /// same addition, the integer taken back off, scaled by 2^-32 (each step
  /// exact), so that a vector unit does it without integer conversions.
  static double fastRounded(double v) {
    return ((v * kFixedUnit + kRoundingShift) - kRoundingShift) * (1.0 / kFixedUnit);
  }
  /// v in fixed point for any |v| below 2^31 (ties away from zero).
  static std::int64_t toFixed(double v) {
    const double s = v * kFixedUnit;
    return static_cast<std::int64_t>(s >= 0.0 ? s + 0.5 : s - 0.5);
  }
  /// Which rounding a particle's sums take: fastFixed while v^2 < 2^18
  /// (every thermal SRD particle), toFixed above; a property of the particle
  /// alone, so the sums stay independent of the order.
  static constexpr double kFastV2 = 262144.0;

  SrdCollision(const Channel& channel, const SolventParams& params);

  const CellList& cells() const { return cells_; }

  /// Particle range [begin, end) of chunk k for n particles.
  static void chunkRange(int k, std::size_t n, std::size_t& begin, std::size_t& end) {
    begin = n * static_cast<std::size_t>(k) / kChunks;
    end = n * static_cast<std::size_t>(k + 1) / kChunks;
  }

  /// Adds particle i to the sums of chunk k and records its cell.
  void bin(int k, SolventParticles& p, std::size_t i, const GridShift& s) {
    const std::uint32_t c = cells_.cellOf(p.x[i], p.y[i], s);
    p.cell[i] = c;
    const double vx = p.vx[i], vy = p.vy[i];
    Slot& a = slots_[k][at(c)];
    if (exact_) {
      addExact(a, vx, vy);
      return;
    }
    a.w[kN] += 1.0;
    a.w[kPx] += vx;
    a.w[kPy] += vy;
    a.w[kV2] += vx * vx + vy * vy;
  }
  /// bin() for the particles [b, e) in two passes: the cells first (a loop
  /// the compiler vectorises), then the sums in particle order, so the
  /// result is bitwise that of bin() one by one. Particles b + j with
  /// skip[j] != 0 are left out (skip may be null); their cell is garbage
  /// until they are binned with bin().
  void binRange(int k, SolventParticles& p, std::size_t b, std::size_t e, const GridShift& s,
                const std::uint8_t* skip = nullptr) {
    assignCells(p, b, e, s);
    sumRange(k, p, b, e, skip);
  }
  /// The first pass of binRange(): the cells of the particles [b, e).
  void assignCells(SolventParticles& p, std::size_t b, std::size_t e, const GridShift& s) const {
    const double* x = p.x.data();
    const double* y = p.y.data();
    std::uint32_t* cell = p.cell.data();
    for (std::size_t i = b; i < e; ++i) cell[i] = cells_.cellOf(x[i], y[i], s);
  }
  /// The second pass of binRange(): the sums of the particles [b, e) into
  /// the cells assignCells() gave them.
  void sumRange(int k, const SolventParticles& p, std::size_t b, std::size_t e, const std::uint8_t* skip) {
    const std::uint32_t* cell = p.cell.data();
    const double* vxs = p.vx.data();
    const double* vys = p.vy.data();
    if (exact_) {
      // The fixed-point values in sub-blocks, in a loop the compiler
      // vectorises, then the (exact) sums in particle order.
      Slot* exact = slots_[k].data();
      const std::ptrdiff_t base = base_;
      constexpr std::size_t kSub = 256;
      alignas(64) double fx[kSub], fy[kSub], f2[kSub];
      alignas(64) std::uint8_t slow[kSub];
      for (std::size_t s0 = b; s0 < e; s0 += kSub) {
        const std::size_t len = std::min(kSub, e - s0);
        for (std::size_t j = 0; j < len; ++j) {
          const double vx = vxs[s0 + j], vy = vys[s0 + j], v2 = vx * vx + vy * vy;
          fx[j] = fastRounded(vx);
          fy[j] = fastRounded(vy);
          f2[j] = fastRounded(v2);
          slow[j] = !(v2 < kFastV2);
        }
        for (std::size_t j = 0; j < len; ++j) {
          const std::size_t i = s0 + j;
          if (skip && skip[i - b]) continue;
          if (slow[j]) {
            addExact(exact[cell[i] - base], vxs[i], vys[i]);
            continue;
          }
          addToSlot(exact[cell[i] - base], fx[j], fy[j], f2[j]);
        }
      }
      return;
    }
    Slot* sums = slots_[k].data();
    const std::ptrdiff_t base = base_;
    for (std::size_t i = b; i < e; ++i) {
      if (skip && skip[i - b]) continue;
      Slot& a = sums[cell[i] - base];
      const double vx = vxs[i], vy = vys[i];
      a.w[kN] += 1.0;
      a.w[kPx] += vx;
      a.w[kPy] += vy;
      a.w[kV2] += vx * vx + vy * vy;
    }
  }
  /// Keeps the cells of the rows [rowBegin - halo, rowEnd + halo) only
  /// (periodic in y): an MPI rank's slab, which it bins and collides, and
  /// the halo rows its mirror wall fill reads (setExactSums). Call before
  /// the first step; the default keeps every row.
  void keepRows(int rowBegin, int rowEnd, int halo);
  /// Turns the sums into one rotation per cell, kept in chunk 0's slot, and
  /// zeroes the other chunks' sums (call inside a parallel region). Only the
  /// rows [rowBegin, rowEnd) of the shifted grid (an MPI rank's; rowEnd < 0:
  /// all); the random numbers are keyed by the global cell.
  void computeRotations(std::uint64_t seed, std::uint64_t step, int rowBegin = 0, int rowEnd = -1);
  /// Applies the cell rotation to particle i (between computeRotations()
  /// and endCollision()).
  void rotate(SolventParticles& p, std::size_t i) const {
    const Slot& r = slots_[0][at(p.cell[i])];
    const double dx = p.vx[i] - r.w[kUx], dy = p.vy[i] - r.w[kUy];
    p.vx[i] = r.w[kUx] + r.w[kCos] * dx - r.w[kSin] * dy;
    p.vy[i] = r.w[kUy] + r.w[kSin] * dx + r.w[kCos] * dy;
  }
  /// Zeroes the rotations, ready for the next step's sums (call inside a
  /// parallel region, after every particle is rotated).
  void endCollision(int rowBegin = 0, int rowEnd = -1);

  // ---- exact sums (an MPI rank's halo of wall cells) ---------------------------
  bool exact() const { return exact_; }
  /// Cell c's exact sums over every chunk (after binning), in fixed point.
  ExactSums exactSums(std::size_t c) const {
    const std::size_t s = wrapped(c);
    ExactSums t{{0, 0, 0, 0}};
    for (const auto& chunk : slots_)
      for (int w = 0; w < 4; ++w) t.w[w] += std::llrint(chunk[s].w[w] * (w == kN ? 1.0 : kFixedUnit));
    return t;
  }
  /// Sets cell c's sums (a cell this rank does not collide: another rank's,
  /// read by the mirror wall fill); clear them with setExactSums(c, {}).
  void setExactSums(std::size_t c, const ExactSums& sums) {
    const std::size_t s = wrapped(c);
    for (auto& chunk : slots_) chunk[s] = Slot{{0, 0, 0, 0}};
    slots_[0][s] = Slot{{static_cast<double>(sums.w[kN]), fromFixed(sums.w[kPx]), fromFixed(sums.w[kPy]),
                         fromFixed(sums.w[kV2])}};
  }

  /// Wall time spent on the virtual wall particles (the mirror references
  /// and the fill of the wall-cut cells) by the thread that does it on one
  /// thread or by thread 0 of the shared tile loop, s: the wall-clock share of
  /// that work in computeRotations.
  double virtualParticleSeconds() const { return virtualSeconds_; }

  /// Bytes held per cell.
  static constexpr std::size_t bytesPerCell() { return kChunks * sizeof(Slot); }
  std::size_t bytes() const { return keptCells() * bytesPerCell(); }

 private:
  // One chunk's slot of a cell. While binning: the sums over the chunk's
  // particles of the cell (count, momentum / m, sum of v^2). In chunk 0,
  // from computeRotations() to endCollision(): the cell's rotation
  // v' = u + [c -s; s c] (v - u), by +-alpha times the thermostat factor.
  struct Slot {
    double w[4];
  };
  enum SumWord { kN = 0, kPx = 1, kPy = 2, kV2 = 3 };
  enum RotationWord { kUx = 0, kUy = 1, kCos = 2, kSin = 3 };
  CellList cells_;  // the shifted grid's side of the cell list
  SolventParams params_;
  double cosA_, sinA_;
  // The cells kept (keepRows): the rows [firstRow_, firstRow_ + keptRows_)
  // of the shifted grid, wrapped in y; a kept cell c of a row that does not
  // wrap is stored at c - base_ (base_ = firstRow_ * columns, 0 by default).
  int firstRow_ = 0, keptRows_ = 0;
  std::ptrdiff_t base_ = 0;
  std::size_t keptCells() const { return static_cast<std::size_t>(keptRows_) * cells_.columns(); }
  /// Where cell c of a binned particle (a row of the slab) is stored.
  std::size_t at(std::uint32_t c) const { return static_cast<std::size_t>(static_cast<std::ptrdiff_t>(c) - base_); }
  /// Where any kept cell c is stored (rows past the periodic edge too).
  std::size_t wrapped(std::size_t c) const {
    const auto ncx = static_cast<std::size_t>(cells_.columns());
    const std::size_t row = c / ncx;
    return storedRow(static_cast<int>(row)) * ncx + (c - row * ncx);
  }
  /// Where row `row` (in [0, rows)) of the kept rows starts, in cells / columns.
  std::size_t storedRow(int row) const {
    int local = row - firstRow_;  // firstRow_ lies in (-rows, rows)
    if (local < 0) local += cells_.rows();
    if (local >= cells_.rows()) local -= cells_.rows();
    return static_cast<std::size_t>(local);
  }
  std::vector<Slot> slots_[kChunks];
  bool exact_ = false;
  /// A fixed-point value as the double it is exactly (|f| < 2^53).
  static double fromFixed(std::int64_t f) { return static_cast<double>(f) * (1.0 / kFixedUnit); }
  /// Adds one particle (count 1, momentum / m, v^2) to a cell's exact sums:
  /// the same four additions as one by one, but as one load, one four-wide
  /// add and one store of the whole slot, which the next particle of the
  /// cell reads back whole (GCC's code for the four scalar adds here stored
  /// the slot four-wide and read it back in parts, which stalls: 8 % of the
  /// exact stream phase on one core. The floating sums keep their scalar
  /// adds, which measured faster). GCC / Clang vector extension: any target.
  static void addToSlot(Slot& a, double px, double py, double v2) {
    using Four = double __attribute__((vector_size(4 * sizeof(double))));
    static_assert(sizeof(Four) == sizeof(Slot) && kN == 0 && kPx == 1 && kPy == 2 && kV2 == 3);
    Four sum;
    std::memcpy(&sum, a.w, sizeof sum);
    sum += Four{1.0, px, py, v2};
    std::memcpy(a.w, &sum, sizeof sum);
  }
  static void addExact(Slot& a, double vx, double vy) {
    const double v2 = vx * vx + vy * vy;
    const bool fast = v2 < kFastV2;
    auto rounded = [fast](double v) { return fast ? fastRounded(v) : fromFixed(toFixed(v)); };
    addToSlot(a, rounded(vx), rounded(vy), rounded(v2));
  }
  // Mirror wall fill: reference fluid of the wall cells of each row, index
  // 2 * row + wall (wall 0: x = 0, wall 1: x = Lx).
  void computeWallReferences(int rowBegin, int rowEnd);
  std::vector<WallReference> wallRef_;
  double virtualSeconds_ = 0.0;
};

}  // namespace clogsim
