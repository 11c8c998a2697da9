#include "sim/ColloidVacf.h"

#include <cmath>

#include <algorithm>

#include "sim/Simulation.h"
#include "sim/SlotRun.h"
#include "sim/SlotSystem.h"

namespace clogsim {

double VacfResult::tauD() const { return D > 0.0 ? radius * radius / D : 0.0; }

namespace {

// Velocities of the colloids (2-D discs or 3-D spheres) correlated over the
// last L + 1 collision steps: a ring buffer and per-colloid sums per lag.
class VacfAccumulator {
 public:
  VacfAccumulator(std::size_t colloids, std::size_t lags, int dims)
      : nc_(colloids), L_(lags), d_(dims), hist_((lags + 1) * colloids * 3, 0.0), sum_((lags + 1) * colloids, 0.0),
        cnt_(lags + 1, 0.0) {}

  /// One sample at step t; vz null in 2-D.
  void add(std::size_t t, const std::vector<double>& vx, const std::vector<double>& vy, const std::vector<double>* vz,
           const std::vector<double>& mass) {
    const std::size_t slot = t % (L_ + 1);
    for (std::size_t i = 0; i < nc_; ++i) {
      double* h = &hist_[(slot * nc_ + i) * 3];
      h[0] = vx[i], h[1] = vy[i], h[2] = vz ? (*vz)[i] : 0.0;
      ke_ += 0.5 * mass[i] * (vz ? vx[i] * vx[i] + vy[i] * vy[i] + h[2] * h[2] : vx[i] * vx[i] + vy[i] * vy[i]);
    }
    for (std::size_t lag = 0; lag <= L_ && lag <= t; ++lag) {
      const std::size_t old = (t - lag) % (L_ + 1);
      for (std::size_t i = 0; i < nc_; ++i) {
        const double* h = &hist_[(old * nc_ + i) * 3];
        sum_[lag * nc_ + i] += vz ? h[0] * vx[i] + h[1] * vy[i] + h[2] * (*vz)[i] : h[0] * vx[i] + h[1] * vy[i];
      }
      cnt_[lag] += 1.0;
    }
    ++samples_;
  }

  /// D = (1/d) integral of the VACF (trapezoid over collision steps of dt).
  VacfResult finish(double dt, double radius) const {
    VacfResult r;
    r.colloids = nc_;
    r.radius = radius;
    r.kineticTemperature = ke_ / static_cast<double>(samples_ * nc_) * 2.0 / d_;
    const double w = d_ == 2 ? 0.25 : 0.5 / d_;  // trapezoid half-weight over d (0.25 kept exact in 2-D)
    std::vector<double> perColloid(nc_, 0.0);
    r.vacf.assign(L_ + 1, 0.0);
    r.runningD.assign(L_ + 1, 0.0);
    for (std::size_t lag = 0; lag <= L_; ++lag) {
      for (std::size_t i = 0; i < nc_; ++i) {
        const double v = cnt_[lag] > 0 ? sum_[lag * nc_ + i] / cnt_[lag] : 0.0;
        r.vacf[lag] += v / static_cast<double>(nc_);
        if (lag > 0) {
          const double prev = cnt_[lag - 1] > 0 ? sum_[(lag - 1) * nc_ + i] / cnt_[lag - 1] : 0.0;
          perColloid[i] += w * (v + prev) * dt;
        }
      }
      if (lag > 0) r.runningD[lag] = r.runningD[lag - 1] + w * (r.vacf[lag] + r.vacf[lag - 1]) * dt;
    }
    r.D = r.runningD[L_];
    if (nc_ > 1) {
      double m = 0.0, m2 = 0.0;
      for (double x : perColloid) {
        m += x;
        m2 += x * x;
      }
      m /= static_cast<double>(nc_);
      r.error = std::sqrt(std::max(0.0, m2 / static_cast<double>(nc_) - m * m) / static_cast<double>(nc_ - 1));
    }
    return r;
  }

 private:
  std::size_t nc_, L_;
  int d_;
  std::vector<double> hist_, sum_, cnt_;
  double ke_ = 0.0;
  std::size_t samples_ = 0;
};

VacfResult slotVacf(const Config& config, std::int64_t warmup, std::int64_t steps, std::int64_t lags) {
  SlotSystem sys(slotBoxOf(config), config.solvent, config.colloids, slotBodyForce(config), config.run.seed);
  sys.advance(warmup);
  const Spheres& s = sys.spheres();
  VacfAccumulator acc(s.size(), static_cast<std::size_t>(lags), 3);
  for (std::int64_t t = 0; t < steps; ++t) {
    acc.add(static_cast<std::size_t>(t), s.vx, s.vy, &s.vz, s.mass);
    sys.step();
  }
  return acc.finish(config.solvent.dt, 0.5 * config.colloids.diameter);
}

}  // namespace

VacfResult measureColloidVacf(const Config& config, std::int64_t warmup, std::int64_t steps, std::int64_t lags) {
  if (config.box.threeD()) return slotVacf(config, warmup, steps, lags);
  Simulation sim(config);
  sim.advance(warmup);
  const Colloids& c = sim.state().colloids;
  VacfAccumulator acc(c.size(), static_cast<std::size_t>(lags), 2);
  for (std::int64_t t = 0; t < steps; ++t) {
    acc.add(static_cast<std::size_t>(t), c.vx, c.vy, nullptr, c.mass);
    sim.advance(1);
  }
  return acc.finish(config.solvent.dt, 0.5 * config.colloids.diameter);
}

}  // namespace clogsim
