#include "solvent/SrdCollision.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/Units.h"
#include "solvent/WallFiller.h"

namespace clogsim {
namespace {
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

SrdCollision::SrdCollision(const Channel& channel, const SolventParams& params)
    : cells_(channel), params_(params) {
  const double alpha = units::degToRad(params.alphaDeg);
  cosA_ = std::cos(alpha);
  sinA_ = std::sin(alpha);
  exact_ = params.exactSums;
  keepRows(0, cells_.rows(), 0);
  wallRef_.assign(static_cast<std::size_t>(2 * cells_.rows()), WallReference{});
}

void SrdCollision::keepRows(int rowBegin, int rowEnd, int halo) {
  const int rows = cells_.rows();
  keptRows_ = std::min(rows, rowEnd - rowBegin + 2 * halo);
  firstRow_ = rowBegin - halo;  // each slab has at least halo rows, so the slab's rows do not wrap
  base_ = static_cast<std::ptrdiff_t>(firstRow_) * cells_.columns();
  for (auto& s : slots_) s.assign(keptCells(), Slot{{0, 0, 0, 0}});
}

void SrdCollision::computeWallReferences(int rowBegin, int rowEnd) {
  const int rows = cells_.rows(), ncx = cells_.columns();
  const int w = mirrorRowsUsed(params_.wallMirrorRows, rows);
  for (int wall = 0; wall < 2; ++wall) {
    const int column = cells_.columnOfWall(wall);
    for (int row = rowBegin; row < rowEnd; ++row) {
      double n = 0, px = 0, py = 0;
      for (int d = -w; d <= w; ++d) {
        if (d == 0) continue;  // not the cell itself: no feedback on its own particles
        const int r = ((row + d) % rows + rows) % rows;
        const std::size_t s = storedRow(r) * ncx + column;  // where cell (r, column) is kept
        for (const auto& chunk : slots_) {
          n += chunk[s].w[kN];
          px += chunk[s].w[kPx];
          py += chunk[s].w[kPy];
        }
      }
      wallRef_[2 * row + wall] = n > 0 ? WallReference{px / n, py / n, n} : WallReference{};
    }
  }
}

void SrdCollision::computeRotations(std::uint64_t seed, std::uint64_t step, int rowBegin, int rowEnd) {
  // Cells are done in tiles, in loops over the tile that the compiler
  // vectorises: the cell totals, the random words (two Philox blocks per
  // cell: word 0 gives the rotation sign, the other seven the uniforms of the
  // thermostat), then u and the thermostat factor. Wall-cut cells and cells
  // with more than kWords particles take a scalar path that continues the
  // same counter sequence with Rng.
  constexpr int kTile = 256;
  constexpr int kWords = 8;
  const auto cellBegin = static_cast<std::ptrdiff_t>(rowBegin) * cells_.columns();
  const auto ncell = (rowEnd < 0 ? static_cast<std::ptrdiff_t>(cells_.cellCount())
                                 : static_cast<std::ptrdiff_t>(rowEnd) * cells_.columns()) - cellBegin;
  const double m = params_.mass, kT = params_.kT, M = params_.density;
  const bool thermostat = params_.thermostat == Thermostat::MaxwellBoltzmannScaling &&
                          step % static_cast<std::uint64_t>(params_.thermostatInterval) == 0;
  const bool fill = params_.virtualWallParticles && cells_.channel().walls();
  const auto key = Rng::key(seed);
  const std::ptrdiff_t tiles = (ncell + kTile - 1) / kTile;
  const bool mirror = fill && params_.wallFill == WallFill::Mirror;
  if (mirror) {
#pragma omp single
    {
      const Clock::time_point t0 = Clock::now();
      computeWallReferences(rowBegin, rowEnd < 0 ? cells_.rows() : rowEnd);  // before any tile zeroes its sums
      virtualSeconds_ += secondsSince(t0);
    }
  }
  const bool timing = omp_get_thread_num() == 0;
#pragma omp for schedule(static)
  for (std::ptrdiff_t tile = 0; tile < tiles; ++tile) {
    const std::ptrdiff_t c0 = cellBegin + tile * kTile, s0 = c0 - base_;  // global cell, and where it is kept
    const int len = static_cast<int>(std::min<std::ptrdiff_t>(kTile, cellBegin + ncell - c0));
    alignas(64) std::uint32_t words[kWords][kTile];
    alignas(64) double n[kTile], px[kTile], py[kTile], v2[kTile];
    alignas(64) double vn[kTile], vpx[kTile], vpy[kTile];  // virtual particles: count, momentum
    for (int j = 0; j < len; ++j) {  // exact sums too: their doubles add up exactly in any order
      Slot t = slots_[0][s0 + j];
      for (int k = 1; k < kChunks; ++k) {
        Slot& o = slots_[k][s0 + j];
        for (int w = 0; w < 4; ++w) t.w[w] += o.w[w];
        o = Slot{{0, 0, 0, 0}};  // ready for the next step (chunk 0's slot: endCollision)
      }
      n[j] = t.w[kN];
      px[j] = t.w[kPx];
      py[j] = t.w[kPy];
      v2[j] = t.w[kV2];
      vn[j] = vpx[j] = vpy[j] = 0.0;
    }
    for (int sub = 0; sub < (thermostat ? 2 : 1); ++sub) {  // words 1-7 only feed the thermostat
      for (int j = 0; j < len; ++j) {
        const auto r = Rng::block(
            Rng::counter(RngStream::Collision, step, static_cast<std::uint32_t>(c0 + j), static_cast<std::uint32_t>(sub)),
            key);
        for (int w = 0; w < 4; ++w) words[4 * sub + w][j] = r.v[w];
      }
    }
    if (fill) {  // the wall-cut columns
      const Clock::time_point t0 = timing ? Clock::now() : Clock::time_point{};
      const int ncx = cells_.columns();
      int column = cells_.columnOfCell(static_cast<std::size_t>(c0));  // one division per tile
      for (int j = 0; j < len; ++j) {
        if (const int wall = cells_.wallOfColumn(column); wall >= 0) {
          Rng wallRng(seed, RngStream::WallFill, step, static_cast<std::uint32_t>(c0 + j));
          const std::size_t row = static_cast<std::size_t>(c0 + j) / static_cast<std::size_t>(ncx);
          const WallReference* ref = mirror ? &wallRef_[2 * row + static_cast<std::size_t>(wall)] : nullptr;
          const VirtualFill v = fillWallCell(n[j], M, m, kT, 0.0, wallRng, ref);
          vn[j] = v.count;
          vpx[j] = v.px;
          vpy[j] = v.py;
        }
        if (++column == ncx) column = 0;
      }
      if (timing) virtualSeconds_ += secondsSince(t0);
    }
    alignas(64) double ux[kTile], uy[kTile], e[kTile], scale[kTile];
    for (int j = 0; j < len; ++j) {  // vectorised: no branches
      // Centre-of-mass velocity, with the virtual particles of a wall-cut cell.
      const double mass = n[j] + vn[j] > 0.0 ? (n[j] + vn[j]) * m : m;
      ux[j] = (px[j] * m + vpx[j]) / mass;
      uy[j] = (py[j] * m + vpy[j]) / mass;
    }
    if (thermostat) {
      for (int j = 0; j < len; ++j) {  // no branches, but std::log keeps it scalar (GCC 12, no fast-math)
        // Relative kinetic energy of the real particles about u, and its
        // canonical draw: Gamma(n - 1) = -log(product of n - 1 uniforms) in
        // a bulk cell (d/2 (n - 1) degrees of freedom, d = 2).
        e[j] = 0.5 * m * (v2[j] - 2.0 * (ux[j] * px[j] + uy[j] * py[j]) + n[j] * (ux[j] * ux[j] + uy[j] * uy[j]));
        const double k = n[j] - 1.0;
        double prod = 1.0;
        for (int w = 1; w < kWords; ++w) prod *= (w <= k) ? Rng::unitOpen(words[w][j]) : 1.0;
        const double ratio = (k >= 1.0 && e[j] > 0.0) ? -std::log(prod) * kT / e[j] : 1.0;
        scale[j] = std::sqrt(ratio);
      }
    } else {
      std::fill(scale, scale + len, 1.0);
    }
    if (thermostat)
      for (int j = 0; j < len; ++j) {
        if (vn[j] > 0.0 || n[j] > kWords) {
          // Scalar path: a fractional shape d/2 (n - n/nTotal) in a wall-cut
          // cell, or more particles than words.
          const double shape = n[j] * (1.0 - 1.0 / (n[j] + vn[j]));
          scale[j] = 1.0;
          if (shape > 0.0 && e[j] > 0.0) {
            Rng rng(seed, RngStream::Collision, step, static_cast<std::uint32_t>(c0 + j), 2);
            const double g = vn[j] > 0.0 ? rng.gamma(shape) : rng.gammaInteger(static_cast<int>(n[j]) - 1);
            scale[j] = std::sqrt(kT * g / e[j]);
          }
        }
      }
    Slot* rot = &slots_[0][s0];  // their sums were read above
    const double cosA = cosA_, sinA = sinA_;
    for (int j = 0; j < len; ++j) {  // vectorised: no branches, no calls
      const double sign = (words[0][j] & 1u) ? 1.0 : -1.0;
      rot[j].w[kUx] = ux[j];
      rot[j].w[kUy] = uy[j];
      rot[j].w[kCos] = scale[j] * cosA;
      rot[j].w[kSin] = sign * scale[j] * sinA;
    }
  }
}

void SrdCollision::endCollision(int rowBegin, int rowEnd) {
  const auto c0 = static_cast<std::ptrdiff_t>(rowBegin) * cells_.columns();
  const auto c1 = rowEnd < 0 ? static_cast<std::ptrdiff_t>(cells_.cellCount())
                             : static_cast<std::ptrdiff_t>(rowEnd) * cells_.columns();
  Slot* r = slots_[0].data();
#pragma omp for schedule(static)
  for (std::ptrdiff_t c = c0; c < c1; ++c) r[c - base_] = Slot{{0, 0, 0, 0}};
}

}  // namespace clogsim
