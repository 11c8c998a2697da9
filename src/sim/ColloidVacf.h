#pragma once
// The colloid velocity autocorrelation function (VACF) and the diffusion
// coefficient it gives, D = (1/d) integral_0^T <V(0).V(t)> dt with d = 2 for
// the discs of a 2-D run and d = 3 for the spheres of a 3-D slot (box.lz > 0)
// (trapezoid rule over collision steps). This is the time mapping of
// docs/MODEL.md section 3: tau_D = R^2 / D in t0 is matched to the physical tau_D.
// Each disc's own integral gives a D_i; the error of D is their spread over
// sqrt(n) (discs far apart are nearly independent).
#include <cstdint>
#include <vector>

#include "sim/Config.h"

namespace clogsim {

struct VacfResult {
  std::vector<double> vacf;    ///< <V(0).V(t)> at lags 0, dt_c, 2 dt_c, ..., a0^2/t0^2
  std::vector<double> runningD;  ///< D integrated up to each lag, a0^2/t0
  double D = 0.0;              ///< a0^2/t0
  double error = 0.0;          ///< standard error of D from the per-disc spread (0 for one disc)
  double kineticTemperature = 0.0;  ///< <M V^2> / d per colloid, kT
  std::size_t colloids = 0;
  double tauD() const;          ///< R^2 / D, t0 (R from the config)
  double radius = 0.0;          ///< R = sigma_cc / 2, a0
};

/// Runs `config` (must have colloids) for warmup + steps collision steps and
/// correlates the disc velocities over `lags` collision steps.
VacfResult measureColloidVacf(const Config& config, std::int64_t warmup, std::int64_t steps, std::int64_t lags);

}  // namespace clogsim
