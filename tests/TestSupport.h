#pragma once
// Shared helpers of the test suite: small configs and simple statistics.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"
#include "sim/Config.h"
#include "sim/State.h"
#include "solvent/SolventParticles.h"

namespace clogsim::test {

/// A small validated config: lx x ly cells, M per cell, no output noise.
inline Config smallConfig(int lx, int ly, XBoundary xb, double M = 5.0) {
  Config c;
  c.box.lx = lx;
  c.box.ly = ly;
  c.box.xBoundary = xb;
  c.solvent.density = M;
  c.run.progress = ProgressMode::Never;
  validate(c);
  return c;
}

/// Least-squares straight line y = intercept + slope x.
struct LineFit {
  double intercept, slope;
};
inline LineFit fitLine(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  return {(sy - slope * sx) / n, slope};
}

/// Kolmogorov-Smirnov test of a sample against the distribution function
/// `cdf`: returns the p-value from the asymptotic Kolmogorov distribution
/// (Stephens' small-n correction).
template <class Cdf>
double ksPValue(std::vector<double> v, Cdf cdf) {
  std::sort(v.begin(), v.end());
  const double n = static_cast<double>(v.size());
  double d = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double F = cdf(v[i]);
    d = std::max({d, F - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - F});
  }
  const double lambda = (std::sqrt(n) + 0.12 + 0.11 / std::sqrt(n)) * d;
  double p = 0.0;
  for (int k = 1; k <= 100; ++k) p += 2.0 * ((k % 2) ? 1.0 : -1.0) * std::exp(-2.0 * k * k * lambda * lambda);
  return std::clamp(p, 0.0, 1.0);
}

/// ksPValue() against N(0, sd^2).
inline double ksNormalPValue(std::vector<double> v, double sd) {
  return ksPValue(std::move(v), [sd](double x) { return 0.5 * std::erfc(-x / (sd * std::sqrt(2.0))); });
}

/// Total kinetic energy sum m v^2 / 2 with m = 1, summed in particle order.
inline double kineticEnergy(const SolventParticles& p) {
  double e = 0;
  for (std::size_t i = 0; i < p.size(); ++i) e += 0.5 * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]);
  return e;
}

/// The state after `steps` steps of `config` on `threads` OpenMP threads
/// (restores the thread count afterwards): for same-seed comparisons.
State stateAfter(const Config& config, std::int64_t steps, int threads);

/// Runs the clogsim binary with `args`; returns the exit code (-1 when a signal
/// ended it) and fills stderr/stdout text. `prefix`: a command put before the
/// binary, such as "env CLOGSIM_VTK_VERBOSE=1".
int runClogsim(const std::string& args, std::string* out = nullptr, std::string* err = nullptr,
               const std::string& prefix = "");

/// The whole content of a file ("" if it cannot be read), and a file written with `text`.
std::string readText(const std::string& path);
void writeText(const std::string& path, const std::string& text);
/// Number of newline characters in `s`.
inline int lineCount(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

/// A fresh empty temporary directory for one test.
std::string tempDir(const std::string& name);

/// Every file of a folder (relative name) with its content: to check that nothing changed.
std::map<std::string, std::string> snapshot(const std::filesystem::path& dir);
/// The lines of a CSV series that are not '#' comments.
std::string dataRows(const std::filesystem::path& csv);
/// After an edit of a checkpoint with HDF5 itself: a new header with the
/// checksum of the edited content, so that a check after the checksum is tested.
void resealCheckpoint(const std::string& path);

}  // namespace clogsim::test
