#include "sim/FieldAverager.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solvent/SrdCollision.h"

namespace clogsim {

FieldAverager::FieldAverager(const Config& config, int row0, int rows)
    : nx_(config.box.lx), ny_(rows > 0 ? rows : config.box.ly), row0_(row0), periodicX_(!config.box.walls()),
      mass_(config.solvent.mass) {
  if (row0 < 0 || row0 + ny_ > config.box.ly) throw std::logic_error("FieldAverager: rows outside the box");
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_;
  for (auto* v : {&n_, &px_, &py_, &thermal_, &dof_}) v->assign(cells, 0.0);
  if (ny_ < config.box.ly) return;  // a slab's rows: sampled from reduced moments only
  chunks_.resize(SrdCollision::kChunks);
  for (ChunkSums& k : chunks_)
    for (auto* v : {&k.n, &k.vx, &k.vy, &k.v2}) v->assign(cells, 0.0);
}

void FieldAverager::add(std::size_t c, double n, double vx, double vy, double v2) {
  n_[c] += n;
  px_[c] += vx;
  py_[c] += vy;
  if (n >= 2.0) {
    thermal_[c] += v2 - (vx * vx + vy * vy) / n;
    dof_[c] += n - 1.0;
  }
}

void FieldAverager::sample(const State& s) {
  if (s.config.solvent.exactSums || s.sample) {  // exact moments (every MPI run): the same on any ranks
    const std::vector<ExactMoments> m = cellMoments(s, row0_, ny_);  // exactly this grid's cells
    for (std::size_t c = 0; c < m.size(); ++c)
      add(c, static_cast<double>(m[c].n), m[c].sumVx(), m[c].sumVy(), m[c].sumV2());
    ++samples_;
    return;
  }
  if (chunks_.empty()) throw std::logic_error("FieldAverager: floating sums of a slab's rows");
  const SolventParticles& p = s.solvent;
  const int nx = nx_, ny = ny_;
#pragma omp parallel for schedule(static, 1)
  for (int k = 0; k < SrdCollision::kChunks; ++k) {
    ChunkSums& a = chunks_[k];
    for (auto* v : {&a.n, &a.vx, &a.vy, &a.v2}) std::fill(v->begin(), v->end(), 0.0);
    std::size_t b, e;
    SrdCollision::chunkRange(k, p.size(), b, e);
    for (std::size_t i = b; i < e; ++i) {
      // Positions lie in [0, Lx] x [0, Ly); x = Lx (a particle on the wall) joins the last column.
      const int ix = std::min(static_cast<int>(p.x[i]), nx - 1);
      const int iy = std::min(static_cast<int>(p.y[i]), ny - 1);
      const std::size_t c = static_cast<std::size_t>(iy) * nx + ix;
      a.n[c] += 1.0;
      a.vx[c] += p.vx[i];
      a.vy[c] += p.vy[i];
      a.v2[c] += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
    }
  }
  const auto cells = static_cast<std::ptrdiff_t>(n_.size());
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t ci = 0; ci < cells; ++ci) {
    const auto c = static_cast<std::size_t>(ci);
    double n = 0, vx = 0, vy = 0, v2 = 0;
    for (const ChunkSums& a : chunks_) {  // in chunk order: the same sums on any thread count
      n += a.n[c];
      vx += a.vx[c];
      vy += a.vy[c];
      v2 += a.v2[c];
    }
    add(c, n, vx, vy, v2);
  }
  ++samples_;
}

std::vector<double> FieldAverager::meanVxOfRow(int j) const {
  std::vector<double> u(static_cast<std::size_t>(nx_), 0.0);
  for (int i = 0; i < nx_; ++i) {
    const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
    if (n_[c] > 0) u[static_cast<std::size_t>(i)] = px_[c] / n_[c];
  }
  return u;
}

CellFields FieldAverager::average(const std::vector<double>* vxBelow, const std::vector<double>* vxAbove) const {
  CellFields f;
  f.nx = nx_;
  f.ny = ny_;
  f.row0 = row0_;
  f.samples = samples_;
  const std::size_t cells = n_.size();
  for (auto* v : {&f.vx, &f.vy, &f.speed, &f.density, &f.temperature, &f.vorticity}) v->assign(cells, 0.0);
  const double ns = samples_ > 0 ? static_cast<double>(samples_) : 1.0;
  for (std::size_t c = 0; c < cells; ++c) {
    if (n_[c] > 0) {
      f.vx[c] = px_[c] / n_[c];
      f.vy[c] = py_[c] / n_[c];
    }
    f.speed[c] = std::hypot(f.vx[c], f.vy[c]);
    f.density[c] = n_[c] / ns;
    f.temperature[c] = dof_[c] > 0 ? mass_ * thermal_[c] / (2.0 * dof_[c]) : 0.0;
  }
  auto at = [&](const std::vector<double>& v, int i, int j) {
    return v[static_cast<std::size_t>(j) * nx_ + i];
  };
  // u_x of row j, for j from -1 to ny: the rows beyond are the neighbours' (a
  // slab), or this grid's own across the periodic y (the whole grid).
  const std::vector<double> below = vxBelow ? *vxBelow : meanVxOfRow(ny_ - 1),
                            above = vxAbove ? *vxAbove : meanVxOfRow(0);
  auto vxAt = [&](int i, int j) {
    if (j < 0) return below[static_cast<std::size_t>(i)];
    if (j >= ny_) return above[static_cast<std::size_t>(i)];
    return at(f.vx, i, j);
  };
  for (int j = 0; j < ny_; ++j) {
    const int jm = j - 1, jp = j + 1;
    for (int i = 0; i < nx_; ++i) {
      int im = i - 1, ip = i + 1;
      double hx = 2.0;
      if (periodicX_) {
        im = (im + nx_) % nx_;
        ip = ip % nx_;
      } else {  // one-sided next to a wall
        if (im < 0) im = 0, hx = 1.0;
        if (ip >= nx_) ip = nx_ - 1, hx = 1.0;
      }
      const double dvydx = (at(f.vy, ip, j) - at(f.vy, im, j)) / hx;
      const double dvxdy = (vxAt(i, jp) - vxAt(i, jm)) / 2.0;
      f.vorticity[static_cast<std::size_t>(j) * nx_ + i] = dvydx - dvxdy;
    }
  }
  return f;
}

void FieldAverager::reset() {
  for (auto* v : {&n_, &px_, &py_, &thermal_, &dof_}) std::fill(v->begin(), v->end(), 0.0);
  samples_ = 0;
}

void FieldAverager::save(NamedArrays& out, const std::string& prefix) const {
  out[prefix + "n"] = n_;
  out[prefix + "px"] = px_;
  out[prefix + "py"] = py_;
  out[prefix + "thermal"] = thermal_;
  out[prefix + "dof"] = dof_;
  out[prefix + "samples"] = {static_cast<double>(samples_)};
}

void FieldAverager::restore(const NamedArrays& in, const std::string& prefix) {
  auto get = [&](const std::string& name, std::vector<double>& dst) {
    const auto it = in.find(prefix + name);
    if (it == in.end() || it->second.size() != dst.size())
      throw std::runtime_error("checkpoint lacks the field sums '" + prefix + name + "' of this grid");
    dst = it->second;
  };
  get("n", n_);
  get("px", px_);
  get("py", py_);
  get("thermal", thermal_);
  get("dof", dof_);
  std::vector<double> ns(1);
  get("samples", ns);
  samples_ = static_cast<std::int64_t>(ns[0]);
}

}  // namespace clogsim
