#include "solvent/Srd3d.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/Errors.h"
#include "core/Random.h"
#include "core/Units.h"
#include "solvent/Rotation3.h"
#include "solvent/WallFiller.h"

namespace clogsim {
namespace {

void checkBox(const SlotBox& box, const SolventParams& params) {
  if (box.lx < 3 || box.ly < 3 || box.lz < 3)
    throw ConfigError("a 3-D slot needs at least 3 cells along each axis (box " + std::to_string(box.lx) + " x " +
                      std::to_string(box.ly) + " x " + std::to_string(box.lz) + ")");
  const double n = params.density * box.volume();
  if (n < 1.0 || n >= 4.0e9)
    throw ConfigError("solvent.density * box volume must give between 1 and 4e9 particles (it gives " +
                      std::to_string(n) + ")");
}

}  // namespace

void initialParticle3(const Slot& slot, const SolventParams& params, std::uint64_t seed, std::uint32_t id,
                      double r[3], double v[3]) {
  const double L[3] = {slot.lx(), slot.ly(), slot.lz()};
  Rng pos(seed, RngStream::InitPosition, 0, id);
  for (int a = 0; a < 3; ++a) r[a] = std::min(pos.uniform() * L[a], std::nextafter(L[a], 0.0));
  Rng vel(seed, RngStream::InitVelocity, 0, id);
  const double sd = std::sqrt(params.kT / params.mass);
  if (params.initialVelocities == InitialVelocities::Maxwell) {
    v[0] = sd * vel.normal();
    v[1] = sd * vel.normal();
    v[2] = sd * vel.normal();
  } else {  // every particle at speed sqrt(3 kT/m), direction uniform on the sphere
    const double u1 = vel.uniform(), u2 = vel.uniform();
    const Vec3 d = uniformAxis(u1, u2);
    v[0] = std::sqrt(3.0) * sd * d.x;
    v[1] = std::sqrt(3.0) * sd * d.y;
    v[2] = std::sqrt(3.0) * sd * d.z;
  }
}

std::size_t initialParticleCount3(const SlotBox& box, const SolventParams& params) {
  checkBox(box, params);
  return static_cast<std::size_t>(std::llround(params.density * box.volume()));
}

Srd3dSolvent::Srd3dSolvent(const SlotBox& box, const SolventParams& params, double g, std::uint64_t seed)
    : slot_(box), params_(params), g_(g), seed_(seed), rule_(slot_, params, seed) {
  const std::size_t n = initialParticleCount3(box, params);
  p_.resize(n);
  double m[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    double r[3], v[3];
    initialParticle3(slot_, params, seed, static_cast<std::uint32_t>(i), r, v);
    p_.x[i] = r[0], p_.y[i] = r[1], p_.z[i] = r[2];
    p_.vx[i] = v[0], p_.vy[i] = v[1], p_.vz[i] = v[2];
    for (int a = 0; a < 3; ++a) m[a] += v[a];
  }
  for (std::size_t i = 0; i < n; ++i) {  // no net momentum: the box does not drift
    p_.vx[i] -= m[0] / static_cast<double>(n);
    p_.vy[i] -= m[1] / static_cast<double>(n);
    p_.vz[i] -= m[2] / static_cast<double>(n);
  }
  for (auto& s : sums_) s.assign(slot_.cellCount(), Sums{0, 0, 0, 0, 0});
  rot_.resize(slot_.cellCount());
}

void Srd3dSolvent::restore(SolventParticles3 p, std::uint64_t step) {
  if (p.size() != p_.size())
    throw ConfigError("the saved slot holds " + std::to_string(p.size()) + " particles, its config " +
                      std::to_string(p_.size()));
  p.cell.assign(p.size(), 0);  // scratch, rebuilt by the next step
  p_ = std::move(p);
  step_ = step;
}

GridShift3 Srd3dSolvent::gridShift(std::uint64_t step) const { return slotGridShift(params_, seed_, step); }

void Srd3dSolvent::advance(std::int64_t steps) {
  for (std::int64_t k = 0; k < steps; ++k) oneStep(nullptr);
}

void Srd3dSolvent::stepHolding(const std::vector<std::uint8_t>& held) {
  if (held.size() != p_.size())
    throw std::logic_error("Srd3dSolvent::stepHolding: one flag per particle expected");
  oneStep(held.data());
}

void Srd3dSolvent::oneStep(const std::uint8_t* held) {
  const GridShift3 s = gridShift(step_);
  clock_.start();
  streamAndBin(s, held);
  clock_.lap(kStreamBin);
  computeRotations();
  clock_.lap(kCells);
  rotateAndZero();
  clock_.lap(kRotate);
  ++step_;
  if (params_.sortInterval > 0 && step_ % static_cast<std::uint64_t>(params_.sortInterval) == 0) {
    sortByCell();
    clock_.lap(kSort);
  }
}

void Srd3dSolvent::streamAndBin(const GridShift3& s, const std::uint8_t* held) {
  // Blocks of kBlock particles: stream (Slot::streamBlock), then the cells (a
  // loop the compiler vectorises), then the sums in particle order. A held
  // particle of the block stays where the MD left it.
  constexpr std::size_t kBlock = kSlotBlock;
  const std::size_t n = p_.size();
  const double dt = params_.dt, g = g_;
#pragma omp parallel for schedule(static, 1)
  for (int k = 0; k < kChunks; ++k) {
    std::size_t b, e;
    chunkRange(k, n, b, e);
    Sums* sums = sums_[k].data();
    std::uint8_t flags[kBlock];
    double *x = p_.x.data(), *y = p_.y.data(), *z = p_.z.data();
    double *vx = p_.vx.data(), *vy = p_.vy.data(), *vz = p_.vz.data();
    std::uint32_t* cell = p_.cell.data();
    for (std::size_t b0 = b; b0 < e; b0 += kBlock) {
      const std::size_t len = std::min(kBlock, e - b0);
      streamSlotBlock(slot_, x + b0, y + b0, z + b0, vx + b0, vy + b0, vz + b0, len, dt, g, flags,
                      held ? held + b0 : nullptr);
      for (std::size_t i = b0; i < b0 + len; ++i) cell[i] = slot_.cellOf(x[i], y[i], z[i], s);
      binSlotBlock(params_.exactSums, sums, cell + b0, vx + b0, vy + b0, vz + b0, len);
    }
  }
}

Srd3dSolvent::Rotation Srd3dSolvent::cellRotation(int ix, int iy, int iz) const {
  const std::size_t c = slot_.cellIndex(ix, iy, iz);
  Sums t = sums_[0][c];
  for (int k = 1; k < kChunks; ++k) t += sums_[k][c];
  Sums ref{0, 0, 0, 0, 0};
  if (rule_.needsReference(ix, iz) && t.n > 0.0) {  // the same column and layer, the rows on either side
    const int rows = slot_.rows(), w = mirrorRowsUsed(params_.wallMirrorRows, rows);
    for (int d = -w; d <= w; ++d) {
      if (d == 0) continue;
      const std::size_t cc = slot_.cellIndex(ix, ((iy + d) % rows + rows) % rows, iz);
      for (const auto& chunk : sums_) ref += chunk[cc];
    }
  }
  return rule_.rotation(t, ref, ix, iy, iz);
}

void Srd3dSolvent::computeRotations() {
  rule_.beginStep(step_);
  const int ncx = slot_.columns(), rows = slot_.rows();
  const auto lines = static_cast<std::ptrdiff_t>(rows) * slot_.layers();  // rows of cells along x, no divisions inside
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t line = 0; line < lines; ++line) {
    const int iy = static_cast<int>(line % rows), iz = static_cast<int>(line / rows);
    const std::size_t c0 = static_cast<std::size_t>(line) * static_cast<std::size_t>(ncx);
    for (int ix = 0; ix < ncx; ++ix) {
      bool empty = true;
      for (const auto& chunk : sums_) empty = empty && chunk[c0 + ix].n == 0.0;
      if (!empty) rot_[c0 + ix] = cellRotation(ix, iy, iz);
    }
  }
}

void rotateAndZeroSums(SolventParticles3& p, const SlotRotation* rot, std::vector<SlotCellSums>* sums, int chunks,
                       std::size_t cells) {
  const auto n = static_cast<std::ptrdiff_t>(p.size());
  const auto ncell = static_cast<std::ptrdiff_t>(cells);
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) rot[p.cell[i]].apply(p.vx[i], p.vy[i], p.vz[i]);
    for (int k = 0; k < chunks; ++k) {  // ready for the next step's sums
      SlotCellSums* chunk = sums[k].data();
#pragma omp for schedule(static) nowait
      for (std::ptrdiff_t c = 0; c < ncell; ++c) chunk[c] = SlotCellSums{0, 0, 0, 0, 0};
    }
  }
}

void Srd3dSolvent::rotateAndZero() {
  // Measured (2026-12-21): fusing this pass into the next step's streaming
  // pass, which saves one read and write of the velocities, was 20-30 %
  // slower on 2 threads (26-28 against 34-39 M particle-steps/s).
  rotateAndZeroSums(p_, rot_.data(), sums_, kChunks, slot_.cellCount());
}

void Srd3dSolvent::sortByCell() {
  // Stable counting sort by fixed cell: a unique order, the same on any number of threads.
  const std::size_t n = p_.size(), nc = slot_.fixedCellCount();
  start_.assign(nc + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    p_.cell[i] = static_cast<std::uint32_t>(slot_.fixedCellOf(p_.x[i], p_.y[i], p_.z[i]));
    ++start_[p_.cell[i] + 1];
  }
  for (std::size_t c = 0; c < nc; ++c) start_[c + 1] += start_[c];
  order_.resize(n);
  for (std::size_t i = 0; i < n; ++i) order_[start_[p_.cell[i]]++] = static_cast<std::uint32_t>(i);
  scratch_.resize(n);
  const auto sn = static_cast<std::ptrdiff_t>(n);
  for (auto* a : {&p_.x, &p_.y, &p_.z, &p_.vx, &p_.vy, &p_.vz}) {
    std::vector<double>& arr = *a;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t j = 0; j < sn; ++j) scratch_[j] = arr[order_[j]];
    arr.swap(scratch_);
  }
}

double Srd3dSolvent::bytesPerParticle() const {
  const double n = static_cast<double>(std::max<std::size_t>(1, p_.size()));
  const double cells = static_cast<double>(slot_.cellCount()) * static_cast<double>(bytesPerCell());
  const double sort = (static_cast<double>(order_.capacity()) + static_cast<double>(start_.capacity())) *
                          sizeof(std::uint32_t) +
                      static_cast<double>(scratch_.capacity()) * sizeof(double);
  return static_cast<double>(SolventParticles3::bytesPerParticle()) + (cells + sort) / n;
}

std::vector<std::pair<std::string, double>> Srd3dSolvent::phaseSeconds() const {
  return {{"stream + bin (one pass)", clock_.seconds(kStreamBin)},
          {"cell rotations + thermostat + virtual particles", clock_.seconds(kCells)},
          {"rotate", clock_.seconds(kRotate)},
          {"sort", clock_.seconds(kSort)}};
}

}  // namespace clogsim
