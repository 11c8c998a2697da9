#include "sim/ColloidVacf.h"

#include <cmath>

#include "sim/Simulation.h"

namespace clogsim {

double VacfResult::tauD() const { return D > 0.0 ? radius * radius / D : 0.0; }

VacfResult measureColloidVacf(const Config& config, std::int64_t warmup, std::int64_t steps, std::int64_t lags) {
  Simulation sim(config);
  sim.advance(warmup);
  const Colloids& c = sim.state().colloids;
  const std::size_t nc = c.size(), L = static_cast<std::size_t>(lags);
  // Ring buffer of the last L + 1 velocities, and per-disc sums per lag.
  std::vector<double> hist((L + 1) * nc * 2, 0.0), sum((L + 1) * nc, 0.0), cnt(L + 1, 0.0);
  double ke = 0.0;
  for (std::int64_t t = 0; t < steps; ++t) {
    const std::size_t now = static_cast<std::size_t>(t);
    const std::size_t slot = now % (L + 1);
    for (std::size_t i = 0; i < nc; ++i) {
      hist[(slot * nc + i) * 2] = c.vx[i];
      hist[(slot * nc + i) * 2 + 1] = c.vy[i];
      ke += 0.5 * c.mass[i] * (c.vx[i] * c.vx[i] + c.vy[i] * c.vy[i]);
    }
    for (std::size_t lag = 0; lag <= L && lag <= now; ++lag) {
      const std::size_t old = (now - lag) % (L + 1);
      for (std::size_t i = 0; i < nc; ++i)
        sum[lag * nc + i] += hist[(old * nc + i) * 2] * c.vx[i] + hist[(old * nc + i) * 2 + 1] * c.vy[i];
      cnt[lag] += 1.0;
    }
    sim.advance(1);
  }
  VacfResult r;
  r.colloids = nc;
  r.radius = 0.5 * config.colloids.diameter;
  r.kineticTemperature = ke / static_cast<double>(steps * static_cast<std::int64_t>(nc));
  const double dt = config.solvent.dt;
  std::vector<double> perDisc(nc, 0.0);
  r.vacf.assign(L + 1, 0.0);
  r.runningD.assign(L + 1, 0.0);
  for (std::size_t lag = 0; lag <= L; ++lag) {
    for (std::size_t i = 0; i < nc; ++i) {
      const double v = cnt[lag] > 0 ? sum[lag * nc + i] / cnt[lag] : 0.0;
      r.vacf[lag] += v / static_cast<double>(nc);
      if (lag > 0) {
        const double prev = cnt[lag - 1] > 0 ? sum[(lag - 1) * nc + i] / cnt[lag - 1] : 0.0;
        perDisc[i] += 0.25 * (v + prev) * dt;  // (1/d) trapezoid, d = 2
      }
    }
    if (lag > 0) r.runningD[lag] = r.runningD[lag - 1] + 0.25 * (r.vacf[lag] + r.vacf[lag - 1]) * dt;
  }
  r.D = r.runningD[L];
  if (nc > 1) {
    double m = 0.0, m2 = 0.0;
    for (double d : perDisc) {
      m += d;
      m2 += d * d;
    }
    m /= static_cast<double>(nc);
    r.error = std::sqrt(std::max(0.0, m2 / static_cast<double>(nc) - m * m) / static_cast<double>(nc - 1));
  }
  return r;
}

}  // namespace clogsim
