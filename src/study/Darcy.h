#pragma once
// The Darcy curve of a set of runs: the steady flux against the pressure
// gradient dP/dy = rho g, and the slope of ln Q against ln(dP/dy) (1 for
// Darcy flow through a clean or a fixed porous channel). Each run's flux is
// its mean after run.warmup, with an error from blocks of two slowest-mode
// lifetimes (the flux stays correlated for about tau = W^2 / (pi^2 nu)).
#include <string>
#include <vector>

namespace clogsim::study {

struct DarcyPoint {
  std::string run;       ///< the run folder
  double gradient = 0;   ///< dP/dy = rho g, kT/a0^3
  double flux = 0;       ///< mean <v_y> Lx after warm-up, a0^2/t0
  double error = 0;      ///< its standard error, a0^2/t0
  int lx = 0, ly = 0;    ///< the box, a0
};

/// The point of one run folder (config.toml, timeseries.csv); throws IoError if it is not a finished run with a flow.
DarcyPoint darcyPoint(const std::string& runDir);

struct DarcyFit {
  double slope = 0, slopeError = 0, intercept = 0;
  double chi2PerDof = 0;
};

/// Weighted least squares of ln Q = a + b ln(dP/dy), weights 1 / sigma(ln Q)^2;
/// the slope's error scaled by sqrt(chi2/dof) when that exceeds 1. Throws
/// ConfigError unless there are two gradients at least.
DarcyFit fitDarcy(const std::vector<DarcyPoint>& points);

}  // namespace clogsim::study
