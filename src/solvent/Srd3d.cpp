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

void chunkRange(int k, std::size_t n, std::size_t& b, std::size_t& e) {
  b = n * static_cast<std::size_t>(k) / Srd3dSolvent::kChunks;
  e = n * static_cast<std::size_t>(k + 1) / Srd3dSolvent::kChunks;
}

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

Srd3dSolvent::Srd3dSolvent(const SlotBox& box, const SolventParams& params, double g, std::uint64_t seed)
    : slot_(box), params_(params), g_(g), seed_(seed), key_(Rng::key(seed)) {
  checkBox(box, params);
  const auto n = static_cast<std::size_t>(std::llround(params.density * box.volume()));
  p_.resize(n);
  const double sd = std::sqrt(params.kT / params.mass);
  const double L[3] = {slot_.lx(), slot_.ly(), slot_.lz()};
  double m[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n; ++i) {
    const auto id = static_cast<std::uint32_t>(i);
    Rng pos(seed, RngStream::InitPosition, 0, id);
    double* r[3] = {&p_.x[i], &p_.y[i], &p_.z[i]};
    for (int a = 0; a < 3; ++a) *r[a] = std::min(pos.uniform() * L[a], std::nextafter(L[a], 0.0));
    Rng vel(seed, RngStream::InitVelocity, 0, id);
    Vec3 v;
    if (params.initialVelocities == InitialVelocities::Maxwell) {
      v.x = sd * vel.normal();
      v.y = sd * vel.normal();
      v.z = sd * vel.normal();
    } else {  // every particle at speed sqrt(3 kT/m), direction uniform on the sphere
      const double u1 = vel.uniform(), u2 = vel.uniform();
      const Vec3 d = uniformAxis(u1, u2);
      v = {std::sqrt(3.0) * sd * d.x, std::sqrt(3.0) * sd * d.y, std::sqrt(3.0) * sd * d.z};
    }
    p_.vx[i] = v.x;
    p_.vy[i] = v.y;
    p_.vz[i] = v.z;
    m[0] += v.x;
    m[1] += v.y;
    m[2] += v.z;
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

GridShift3 Srd3dSolvent::gridShift(std::uint64_t step) const {
  if (!params_.gridShift) return {};
  Rng rng(seed_, RngStream::GridShift, step, 0);
  const double sx = rng.uniform(), sy = rng.uniform();
  return {sx, sy, rng.uniform()};
}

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
  // particle of the block is put back where it was before the stream.
  constexpr std::size_t kBlock = 256;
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
      std::size_t kept = 0;
      std::uint32_t keptAt[kBlock];
      double keptState[kBlock][6];
      if (held)
        for (std::size_t i = b0; i < b0 + len; ++i)
          if (held[i]) {
            keptAt[kept] = static_cast<std::uint32_t>(i);
            const double v[6] = {x[i], y[i], z[i], vx[i], vy[i], vz[i]};
            std::copy(v, v + 6, keptState[kept++]);
          }
      slot_.streamBlock(x + b0, y + b0, z + b0, vx + b0, vy + b0, vz + b0, len, dt, g, flags);
      for (std::size_t q = 0; q < kept; ++q) {
        const std::uint32_t i = keptAt[q];
        const double* v = keptState[q];
        x[i] = v[0], y[i] = v[1], z[i] = v[2], vx[i] = v[3], vy[i] = v[4], vz[i] = v[5];
      }
      for (std::size_t i = b0; i < b0 + len; ++i) cell[i] = slot_.cellOf(x[i], y[i], z[i], s);
      for (std::size_t i = b0; i < b0 + len; ++i) {
        Sums& a = sums[cell[i]];
        a.n += 1.0;
        a.px += vx[i];
        a.py += vy[i];
        a.pz += vz[i];
        a.v2 += vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i];
      }
    }
  }
}

Srd3dSolvent::Rotation Srd3dSolvent::cellRotation(int ix, int iy, int iz, bool thermostat, double cosA,
                                                  double sinA) const {
  const std::size_t c = slot_.cellIndex(ix, iy, iz);
  Sums t = sums_[0][c];
  for (int k = 1; k < kChunks; ++k) {
    const Sums& o = sums_[k][c];
    t = {t.n + o.n, t.px + o.px, t.py + o.py, t.pz + o.pz, t.v2 + o.v2};
  }
  const double m = params_.mass, kT = params_.kT, M = params_.density;
  VirtualFill3 v;
  if (params_.virtualWallParticles && slot_.wallCut(ix, iz) && t.n > 0.0) {
    WallReference3 ref;
    if (params_.wallFill == WallFill::Mirror) {  // the same column and layer, the rows on either side
      const int rows = slot_.rows(), w = mirrorRowsUsed(params_.wallMirrorRows, rows);
      double rn = 0, rx = 0, ry = 0, rz = 0;
      for (int d = -w; d <= w; ++d) {
        if (d == 0) continue;
        const std::size_t cc = slot_.cellIndex(ix, ((iy + d) % rows + rows) % rows, iz);
        for (const auto& chunk : sums_) {
          rn += chunk[cc].n;
          rx += chunk[cc].px;
          ry += chunk[cc].py;
          rz += chunk[cc].pz;
        }
      }
      if (rn > 0.0) ref = {rx / rn, ry / rn, rz / rn, rn};
    }
    Rng wallRng(seed_, RngStream::WallFill, step_, static_cast<std::uint32_t>(c));
    v = fillWallCell3(t.n, M, m, kT, wallRng, params_.wallFill == WallFill::Mirror ? &ref : nullptr);
  }
  const double mass = t.n + v.count > 0.0 ? (t.n + v.count) * m : m;
  const double ux = (t.px * m + v.px) / mass, uy = (t.py * m + v.py) / mass, uz = (t.pz * m + v.pz) / mass;
  const auto words = Rng::block(Rng::counter(RngStream::Collision, step_, static_cast<std::uint32_t>(c), 0), key_);
  const double sign = (words.v[0] & 1u) ? 1.0 : -1.0;
  const Vec3 axis = uniformAxis(Rng::unitOpen(words.v[1]), Rng::unitOpen(words.v[2]));
  double scale = 1.0;
  if (thermostat && t.n > 1.0) {
    Rng rng(seed_, RngStream::Collision, step_, static_cast<std::uint32_t>(c), 1);
    const double e = 0.5 * m * (t.v2 - 2.0 * (ux * t.px + uy * t.py + uz * t.pz) + t.n * (ux * ux + uy * uy + uz * uz));
    const double shape = 1.5 * (v.count > 0.0 ? t.n * (1.0 - 1.0 / (t.n + v.count)) : t.n - 1.0);
    if (e > 0.0) scale = std::sqrt(kT * rng.gamma(shape) / e);
  }
  const double d = std::sqrt(scale * (1.0 - cosA));
  return {ux, uy, uz, d * axis.x, d * axis.y, d * axis.z, scale * cosA, d > 0.0 ? sign * scale * sinA / d : 0.0};
}

void Srd3dSolvent::computeRotations() {
  const double alpha = units::degToRad(params_.alphaDeg), cosA = std::cos(alpha), sinA = std::sin(alpha);
  const bool thermostat = params_.thermostat == Thermostat::MaxwellBoltzmannScaling &&
                          step_ % static_cast<std::uint64_t>(params_.thermostatInterval) == 0;
  const int ncx = slot_.columns(), rows = slot_.rows();
  const auto lines = static_cast<std::ptrdiff_t>(rows) * slot_.layers();  // rows of cells along x, no divisions inside
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t line = 0; line < lines; ++line) {
    const int iy = static_cast<int>(line % rows), iz = static_cast<int>(line / rows);
    const std::size_t c0 = static_cast<std::size_t>(line) * static_cast<std::size_t>(ncx);
    for (int ix = 0; ix < ncx; ++ix) {
      bool empty = true;
      for (const auto& chunk : sums_) empty = empty && chunk[c0 + ix].n == 0.0;
      if (!empty) rot_[c0 + ix] = cellRotation(ix, iy, iz, thermostat, cosA, sinA);
    }
  }
}

void Srd3dSolvent::rotateAndZero() {
  // Measured (2026-12-21): fusing this pass into the next step's streaming
  // pass, which saves one read and write of the velocities, was 20-30 %
  // slower on 2 threads (26-28 against 34-39 M particle-steps/s).
  const auto n = static_cast<std::ptrdiff_t>(p_.size());
  const auto ncell = static_cast<std::ptrdiff_t>(slot_.cellCount());
  const Rotation* rot = rot_.data();
#pragma omp parallel
  {
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i) rotateParticle(rot[p_.cell[i]], p_.vx[i], p_.vy[i], p_.vz[i]);
    for (auto& chunk : sums_) {  // ready for the next step's sums
#pragma omp for schedule(static) nowait
      for (std::ptrdiff_t c = 0; c < ncell; ++c) chunk[c] = Sums{0, 0, 0, 0, 0};
    }
  }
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
