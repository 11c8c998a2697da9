#include "sim/SolventSums.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/State.h"
#include "solvent/SrdCollision.h"

namespace clogsim {
namespace {

constexpr int kChunks = SrdCollision::kChunks;

// v in fixed point, rounded to nearest by the FPU (one instruction, no
// branch on the sign: the velocities' signs are random); valid for |v| <
// 2^31 a0/t0 and v^2 < 2^31, far beyond any SRD particle.
std::int64_t fixed(double v) { return std::llrint(v * SrdCollision::kFixedUnit); }

void add(ExactMoments& m, double vx, double vy) {
  m.n += 1;
  m.vx += fixed(vx);
  m.vy += fixed(vy);
  m.v2 += fixed(vx * vx + vy * vy);
}

// Sums particle chunks in parallel into per-chunk copies of `out`, then adds
// the copies (integers: any order gives the same moments).
template <class Bin>
void sumChunks(const SolventParticles& p, std::span<ExactMoments> out, Bin&& bin) {
  std::vector<std::vector<ExactMoments>> part(kChunks, std::vector<ExactMoments>(out.size()));
#pragma omp parallel for schedule(static, 1)
  for (int k = 0; k < kChunks; ++k) {
    std::size_t b, e;
    SrdCollision::chunkRange(k, p.size(), b, e);
    for (std::size_t i = b; i < e; ++i) add(part[static_cast<std::size_t>(k)][bin(i)], p.vx[i], p.vy[i]);
  }
  for (const std::vector<ExactMoments>& q : part)
    for (std::size_t c = 0; c < out.size(); ++c) out[c] += q[c];
}

const SolventSample* sampleAt(const State& s) {
  return s.sample && s.sample->step == s.step ? s.sample.get() : nullptr;
}

[[noreturn]] void notReduced(const State& s, const char* what) {
  throw std::logic_error(std::string("output at step ") + std::to_string(s.step) + " reads the solvent's " + what +
                         ", which the MPI ranks did not reduce at this step (an output schedule out of step)");
}

}  // namespace

double ExactMoments::sumVx() const { return static_cast<double>(vx) / SrdCollision::kFixedUnit; }
double ExactMoments::sumVy() const { return static_cast<double>(vy) / SrdCollision::kFixedUnit; }
double ExactMoments::sumV2() const { return static_cast<double>(v2) / SrdCollision::kFixedUnit; }

void addStripMoments(const SolventParticles& p, double width, std::span<ExactMoments> strips) {
  const int bins = static_cast<int>(strips.size());
  sumChunks(p, strips, [&](std::size_t i) {
    return static_cast<std::size_t>(std::clamp(static_cast<int>(p.x[i] / width), 0, bins - 1));
  });
}

void addCellMoments(const SolventParticles& p, int lx, int ly, int row0, std::vector<ExactMoments>& cells) {
  const int rows = static_cast<int>(cells.size() / static_cast<std::size_t>(lx));
  auto rowOf = [&](std::size_t i) { return ((std::min(static_cast<int>(p.y[i]), ly - 1) - row0) % ly + ly) % ly; };
  for (std::size_t i = 0; i < p.size(); ++i)  // first, outside the threads: a clear error
    if (rowOf(i) >= rows)
      throw std::logic_error("addCellMoments: a particle at y = " + std::to_string(p.y[i]) + " outside rows " +
                             std::to_string(row0) + " + " + std::to_string(rows));
  sumChunks(p, cells, [&](std::size_t i) {
    const int ix = std::min(static_cast<int>(p.x[i]), lx - 1);
    return static_cast<std::size_t>(rowOf(i)) * static_cast<std::size_t>(lx) + static_cast<std::size_t>(ix);
  });
}

std::vector<ExactMoments> stripMoments(const State& s, int bins, double width,
                                       std::vector<ExactMoments> SolventSample::*fromSample) {
  if (const SolventSample* r = sampleAt(s); r && !(r->*fromSample).empty()) {
    if ((r->*fromSample).size() != static_cast<std::size_t>(bins))
      throw std::logic_error("stripMoments: the ranks reduced " + std::to_string((r->*fromSample).size()) +
                             " strips, the output reads " + std::to_string(bins));
    return r->*fromSample;
  }
  if (s.sample) notReduced(s, "strip sums");
  std::vector<ExactMoments> strips(static_cast<std::size_t>(bins));
  addStripMoments(s.solvent, width, strips);
  return strips;
}

std::vector<ExactMoments> cellMoments(const State& s, int row0, int rows) {
  const int lx = s.config.box.lx, ly = s.config.box.ly;
  if (const SolventSample* r = sampleAt(s);
      r && r->cellRow0 == row0 && r->cells.size() == static_cast<std::size_t>(lx) * static_cast<std::size_t>(rows))
    return r->cells;
  if (const SolventSample* r = sampleAt(s); r && row0 == 0 && rows == ly && !r->gridCells.empty()) return r->gridCells;
  if (s.sample) notReduced(s, "cell sums");
  if (row0 != 0 || rows != ly) throw std::logic_error("cellMoments: a slab's rows are reduced, never summed here");
  std::vector<ExactMoments> cells(static_cast<std::size_t>(lx) * static_cast<std::size_t>(ly));
  addCellMoments(s.solvent, lx, ly, 0, cells);
  return cells;
}

}  // namespace clogsim
