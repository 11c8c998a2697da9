#include "sim/FieldAverager.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace clogsim {

FieldAverager::FieldAverager(const Config& config)
    : nx_(config.box.lx), ny_(config.box.ly), periodicX_(!config.box.walls()), mass_(config.solvent.mass) {
  const std::size_t cells = static_cast<std::size_t>(nx_) * ny_;
  for (auto* v : {&n_, &px_, &py_, &thermal_, &dof_, &sn_, &sx_, &sy_, &s2_}) v->assign(cells, 0.0);
}

void FieldAverager::sample(const State& s) {
  const SolventParticles& p = s.solvent;
  std::fill(sn_.begin(), sn_.end(), 0.0);
  std::fill(sx_.begin(), sx_.end(), 0.0);
  std::fill(sy_.begin(), sy_.end(), 0.0);
  std::fill(s2_.begin(), s2_.end(), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    // Positions lie in [0, Lx] x [0, Ly); clamp x = Lx (a particle on the wall) into the last column.
    const int ix = std::min(static_cast<int>(p.x[i]), nx_ - 1);
    const int iy = std::min(static_cast<int>(p.y[i]), ny_ - 1);
    const std::size_t c = static_cast<std::size_t>(iy) * nx_ + ix;
    sn_[c] += 1.0;
    sx_[c] += p.vx[i];
    sy_[c] += p.vy[i];
    s2_[c] += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
  }
  for (std::size_t c = 0; c < sn_.size(); ++c) {
    n_[c] += sn_[c];
    px_[c] += sx_[c];
    py_[c] += sy_[c];
    if (sn_[c] >= 2.0) {
      thermal_[c] += s2_[c] - (sx_[c] * sx_[c] + sy_[c] * sy_[c]) / sn_[c];
      dof_[c] += sn_[c] - 1.0;
    }
  }
  ++samples_;
}

CellFields FieldAverager::average() const {
  CellFields f;
  f.nx = nx_;
  f.ny = ny_;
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
  for (int j = 0; j < ny_; ++j) {
    const int jm = (j + ny_ - 1) % ny_, jp = (j + 1) % ny_;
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
      const double dvxdy = (at(f.vx, i, jp) - at(f.vx, i, jm)) / 2.0;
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
