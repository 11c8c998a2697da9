#include "sim/Observables.h"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "sim/SolventSums.h"
#include "solvent/SrdCollision.h"

namespace clogsim {
namespace {

constexpr int kChunks = SrdCollision::kChunks;

// Per-strip sums of one chunk of particles.
struct StripSums {
  std::vector<double> n, vx, vy;
  double v2 = 0;
  explicit StripSums(int bins) : n(bins, 0.0), vx(bins, 0.0), vy(bins, 0.0) {}
};

template <class F>
void forChunks(std::size_t n, F&& f) {
#pragma omp parallel for schedule(static, 1)
  for (int k = 0; k < kChunks; ++k) {
    std::size_t b, e;
    SrdCollision::chunkRange(k, n, b, e);
    f(k, b, e);
  }
}

int stripOf(double x, double width, int bins) {
  return std::clamp(static_cast<int>(x / width), 0, bins - 1);
}

// The flow of N particles from their sums: velocity (sx, sy), v^2, and
// sum over the B occupied strips of |sum v|^2 / n.
FlowMoments flowFromSums(double sx, double sy, double v2, double flowKinetic, double N, int occupied, double mass,
                         int lx) {
  FlowMoments f;
  f.px = mass * sx;
  f.py = mass * sy;
  f.kinetic = 0.5 * mass * v2;
  f.meanVx = sx / N;
  f.meanVy = sy / N;
  f.flux = f.meanVy * lx;
  f.temperature = mass * (v2 - flowKinetic) / (2.0 * (N - occupied));
  return f;
}

// The same arithmetic as the floating sums below, on exact strip moments.
FlowMoments flowOf(const std::vector<ExactMoments>& strips, double mass, int lx) {
  double sx = 0, sy = 0, v2 = 0, flowKinetic = 0, N = 0;
  int occupied = 0;
  for (const ExactMoments& m : strips) {
    const double n = static_cast<double>(m.n), vx = m.sumVx(), vy = m.sumVy();
    N += n;
    sx += vx;
    sy += vy;
    v2 += m.sumV2();
    if (m.n > 0) {
      flowKinetic += (vx * vx + vy * vy) / n;
      ++occupied;
    }
  }
  return flowFromSums(sx, sy, v2, flowKinetic, N, occupied, mass, lx);
}

}  // namespace

FlowMoments measureFlow(const State& s) {
  if (s.config.solvent.exactSums || s.sample)
    return flowOf(stripMoments(s, s.config.box.lx, 1.0, &SolventSample::flowStrips), s.config.solvent.mass,
                  s.config.box.lx);
  const SolventParticles& p = s.solvent;
  const int bins = s.config.box.lx;
  const double width = 1.0;
  std::vector<StripSums> part(kChunks, StripSums(bins));
  forChunks(p.size(), [&](int k, std::size_t b, std::size_t e) {
    StripSums& a = part[k];
    for (std::size_t i = b; i < e; ++i) {
      const int j = stripOf(p.x[i], width, bins);
      a.n[j] += 1.0;
      a.vx[j] += p.vx[i];
      a.vy[j] += p.vy[i];
      a.v2 += p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i];
    }
  });
  const double m = s.config.solvent.mass;
  double sx = 0, sy = 0, v2 = 0, flowKinetic = 0;
  int occupied = 0;
  for (int j = 0; j < bins; ++j) {
    double n = 0, vx = 0, vy = 0;
    for (const StripSums& a : part) {
      n += a.n[j];
      vx += a.vx[j];
      vy += a.vy[j];
    }
    sx += vx;
    sy += vy;
    if (n > 0) {
      flowKinetic += (vx * vx + vy * vy) / n;
      ++occupied;
    }
  }
  for (const StripSums& a : part) v2 += a.v2;
  return flowFromSums(sx, sy, v2, flowKinetic, static_cast<double>(p.size()), occupied, m, s.config.box.lx);
}

VelocityProfile::VelocityProfile(const Box& box, int bins, std::int64_t samplesPerBlock)
    : lx_(box.lx), width_(box.lx / static_cast<double>(bins)), sumVy_(bins, 0.0), sumVx_(bins, 0.0),
      count_(bins, 0.0), samplesPerBlock_(samplesPerBlock), blockVy_(bins, 0.0) {}

void VelocityProfile::sample(const State& s) {
  const int nb = bins();
  if (s.config.solvent.exactSums || s.sample) {
    const std::vector<ExactMoments> m = stripMoments(s, nb, width_, &SolventSample::profileStrips);
    std::vector<double> n(nb), vy(nb), vx(nb);
    for (int j = 0; j < nb; ++j) {
      n[j] = static_cast<double>(m[j].n);
      vx[j] = m[j].sumVx();
      vy[j] = m[j].sumVy();
    }
    addSample(n, vx, vy);
    return;
  }
  const SolventParticles& p = s.solvent;
  std::vector<StripSums> part(kChunks, StripSums(nb));
  forChunks(p.size(), [&](int k, std::size_t b, std::size_t e) {
    StripSums& a = part[k];
    for (std::size_t i = b; i < e; ++i) {
      const int j = stripOf(p.x[i], width_, nb);
      a.n[j] += 1.0;
      a.vx[j] += p.vx[i];
      a.vy[j] += p.vy[i];
    }
  });
  std::vector<double> n(nb, 0.0), vy(nb, 0.0);
  for (const StripSums& a : part)
    for (int j = 0; j < nb; ++j) {
      n[j] += a.n[j];
      vy[j] += a.vy[j];
      sumVx_[j] += a.vx[j];
    }
  addSample(n, {}, vy);
}

void VelocityProfile::addSample(const std::vector<double>& n, const std::vector<double>& vx,
                                const std::vector<double>& vy) {
  const int nb = bins();
  for (int j = 0; j < nb; ++j) {
    if (!vx.empty()) sumVx_[j] += vx[j];
    count_[j] += n[j];
    sumVy_[j] += vy[j];
    blockVy_[j] += n[j] > 0 ? vy[j] / n[j] : 0.0;
  }
  ++samples_;
  if (samplesPerBlock_ > 0 && samples_ % samplesPerBlock_ == 0) {
    for (double& v : blockVy_) v /= static_cast<double>(samplesPerBlock_);
    blockMeans_.push_back(blockVy_);
    std::fill(blockVy_.begin(), blockVy_.end(), 0.0);
  }
}

ParabolaFit VelocityProfile::fitMeans(const std::vector<double>& x, const std::vector<double>& v, double lx,
                                      double g) {
  const auto nb = static_cast<Eigen::Index>(x.size());
  Eigen::MatrixXd A(nb, 3);
  Eigen::VectorXd b(nb);
  for (Eigen::Index i = 0; i < nb; ++i) {
    A(i, 0) = 1.0;
    A(i, 1) = x[i];
    A(i, 2) = x[i] * x[i];
    b(i) = v[i];
  }
  const Eigen::Vector3d c = A.colPivHouseholderQr().solve(b);
  ParabolaFit f;
  f.c0 = c(0);
  f.c1 = c(1);
  f.c2 = c(2);
  f.viscosity = f.c2 != 0.0 ? -g / (2.0 * f.c2) : 0.0;
  f.centreVelocity = f.at(0.5 * lx);
  if (f.centreVelocity != 0.0) {
    f.slipLow = f.at(0.0) / f.centreVelocity;
    f.slipHigh = f.at(lx) / f.centreVelocity;
  }
  return f;
}

ParabolaFit VelocityProfile::fit(double bodyForce) const {
  std::vector<double> x(bins()), v(bins());
  for (int b = 0; b < bins(); ++b) {
    x[b] = binCentre(b);
    v[b] = vy(b);
  }
  return fitMeans(x, v, lx_, bodyForce);
}

std::vector<ParabolaFit> VelocityProfile::blockFits(double bodyForce) const {
  std::vector<double> x(bins());
  for (int b = 0; b < bins(); ++b) x[b] = binCentre(b);
  std::vector<ParabolaFit> fits;
  for (const std::vector<double>& v : blockMeans_) fits.push_back(fitMeans(x, v, lx_, bodyForce));
  return fits;
}

void VelocityProfile::save(NamedArrays& out, const std::string& prefix) const {
  out[prefix + "sum_vy"] = sumVy_;
  out[prefix + "sum_vx"] = sumVx_;
  out[prefix + "count"] = count_;
  out[prefix + "block_vy"] = blockVy_;
  std::vector<double> blocks;
  for (const std::vector<double>& b : blockMeans_) blocks.insert(blocks.end(), b.begin(), b.end());
  out[prefix + "block_means"] = blocks;  // one strip profile after the other
  out[prefix + "samples"] = {static_cast<double>(samples_)};
}

void VelocityProfile::restore(const NamedArrays& in, const std::string& prefix) {
  auto get = [&](const std::string& name, std::size_t size) -> const std::vector<double>& {
    const auto it = in.find(prefix + name);
    if (it == in.end() || (size > 0 && it->second.size() != size))
      throw std::runtime_error("checkpoint lacks the profile sums '" + prefix + name + "' of this channel");
    return it->second;
  };
  const std::size_t nb = count_.size();
  sumVy_ = get("sum_vy", nb);
  sumVx_ = get("sum_vx", nb);
  count_ = get("count", nb);
  blockVy_ = get("block_vy", nb);
  const std::vector<double>& blocks = get("block_means", 0);
  if (blocks.size() % nb != 0) throw std::runtime_error("checkpoint: profile block sums do not fit this channel");
  blockMeans_.clear();
  for (std::size_t b = 0; b < blocks.size(); b += nb)
    blockMeans_.emplace_back(blocks.begin() + static_cast<std::ptrdiff_t>(b),
                             blocks.begin() + static_cast<std::ptrdiff_t>(b + nb));
  samples_ = static_cast<std::int64_t>(get("samples", 1)[0]);
}

}  // namespace clogsim
