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
#include <cstdint>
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
    CellSums& a = sums_[k][c];
    const double vx = p.vx[i], vy = p.vy[i];
    a.n += 1.0;
    a.px += vx;
    a.py += vy;
    a.v2 += vx * vx + vy * vy;
  }
  /// bin() for the particles [b, e) in two passes: the cells first (a loop
  /// the compiler vectorises), then the sums in particle order, so the
  /// result is bitwise that of bin() one by one. Particles b + j with
  /// skip[j] != 0 are left out (skip may be null); their cell is garbage
  /// until they are binned with bin().
  void binRange(int k, SolventParticles& p, std::size_t b, std::size_t e, const GridShift& s,
                const std::uint8_t* skip = nullptr) {
    const double* x = p.x.data();
    const double* y = p.y.data();
    std::uint32_t* cell = p.cell.data();
    for (std::size_t i = b; i < e; ++i) cell[i] = cells_.cellOf(x[i], y[i], s);
    CellSums* sums = sums_[k].data();
    const double* vxs = p.vx.data();
    const double* vys = p.vy.data();
    for (std::size_t i = b; i < e; ++i) {
      if (skip && skip[i - b]) continue;
      CellSums& a = sums[cell[i]];
      const double vx = vxs[i], vy = vys[i];
      a.n += 1.0;
      a.px += vx;
      a.py += vy;
      a.v2 += vx * vx + vy * vy;
    }
  }
  /// Turns the sums into one rotation per cell and zeroes the sums (call
  /// inside a parallel region).
  void computeRotations(std::uint64_t seed, std::uint64_t step);
  /// Applies the cell rotation to particle i.
  void rotate(SolventParticles& p, std::size_t i) const {
    const CellRotation& r = rotation_[p.cell[i]];
    const double dx = p.vx[i] - r.ux, dy = p.vy[i] - r.uy;
    p.vx[i] = r.ux + r.c * dx - r.s * dy;
    p.vy[i] = r.uy + r.s * dx + r.c * dy;
  }

  /// Wall time spent on the virtual wall particles (the mirror references
  /// and the fill of the wall-cut cells) by the thread that does it on one
  /// thread or by thread 0 of the shared tile loop, s: the wall-clock share of
  /// that work in computeRotations.
  double virtualParticleSeconds() const { return virtualSeconds_; }

  /// Bytes held per cell.
  static constexpr std::size_t bytesPerCell() { return kChunks * sizeof(CellSums) + sizeof(CellRotation); }
  std::size_t bytes() const { return cells_.cellCount() * bytesPerCell(); }

 private:
  // Per-chunk sums over the particles of one cell: count, momentum / m and
  // sum of v^2.
  struct CellSums {
    double n, px, py, v2;
  };
  // v' = u + [c -s; s c] (v - u): rotation by +-alpha times the thermostat factor.
  struct CellRotation {
    double ux, uy, c, s;
  };
  CellList cells_;  // the shifted grid's side of the cell list
  SolventParams params_;
  double cosA_, sinA_;
  std::vector<CellSums> sums_[kChunks];
  std::vector<CellRotation> rotation_;
  // Mirror wall fill: reference fluid of the wall cells of each row, index
  // 2 * row + wall (wall 0: x = 0, wall 1: x = Lx).
  void computeWallReferences();
  std::vector<WallReference> wallRef_;
  double virtualSeconds_ = 0.0;
};

}  // namespace clogsim
