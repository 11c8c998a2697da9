#include "study/Darcy.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include "core/CsvTable.h"
#include "core/Errors.h"
#include "io/ConfigFile.h"
#include "sim/CleanReference.h"

namespace clogsim::study {
namespace fs = std::filesystem;

DarcyPoint darcyPoint(const std::string& dir) {
  const fs::path cfgPath = fs::path(dir) / "config.toml";
  if (!fs::is_regular_file(cfgPath)) throw IoError("'" + dir + "' is not a run folder (no config.toml)");
  Config c;
  loadConfigFile(c, cfgPath.string());
  const CsvTable t = CsvTable::read((fs::path(dir) / "timeseries.csv").string());
  const auto& step = t.column("step");
  const auto& flux = t.column("flux");
  // Mean flux after run.warmup, and its error from blocks of two slowest-mode lifetimes
  // (sim/CleanReference.h: the flux stays correlated for about tau).
  const double tauSteps = slowestModeLifetime(c) / c.solvent.dt;
  const auto block = static_cast<std::int64_t>(std::ceil(2.0 * tauSteps));
  std::map<std::int64_t, std::pair<double, int>> blocks;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < t.rows(); ++i)
    if (step[i] > static_cast<double>(c.run.warmup)) {
      sum += flux[i];
      ++n;
      auto& b = blocks[(static_cast<std::int64_t>(step[i]) - c.run.warmup - 1) / block];
      b.first += flux[i];
      ++b.second;
    }
  if (n == 0) throw IoError("'" + dir + "': no time-series row after run.warmup = " + std::to_string(c.run.warmup));
  // Complete blocks only (the last may be short); at least 3 for an error, else the thermal bound.
  std::vector<double> means;
  const int full = blocks.empty() ? 0 : std::max_element(blocks.begin(), blocks.end(), [](auto& a, auto& b) {
                                          return a.second.second < b.second.second;
                                        })->second.second;
  for (const auto& [k, b] : blocks)
    if (b.second == full) means.push_back(b.first / b.second);
  double err = 0.0;
  if (means.size() >= 3) {
    double m = 0, m2 = 0;
    for (double v : means) {
      m += v;
      m2 += v * v;
    }
    const double nb = static_cast<double>(means.size());
    m /= nb;
    err = std::sqrt(std::max(0.0, m2 / nb - m * m) / (nb - 1.0));
  } else {
    const double span = static_cast<double>(c.run.steps - c.run.warmup) * c.solvent.dt;
    const double thermal =
        std::sqrt(c.solvent.kT / (c.solvent.mass * static_cast<double>(solventParticleCount(c))));
    err = c.box.lx * thermal * std::sqrt(std::max(1.0, 2.0 * tauSteps * c.solvent.dt / std::max(span, 1e-9)));
  }
  const double gradient = c.solvent.density * c.solvent.mass * bodyForce(c);
  if (!(gradient > 0.0) || !(sum / static_cast<double>(n) > 0.0))
    throw IoError("'" + dir + "': the pressure gradient and the mean flux must be > 0 for a log-log fit");
  return {dir, gradient, sum / static_cast<double>(n), err, c.box.lx, c.box.ly};
}

DarcyFit fitDarcy(const std::vector<DarcyPoint>& pts) {
  if (pts.size() < 2) throw ConfigError("darcy needs at least two run folders (different gradients)");
  // Weighted least squares of ln Q = a + b ln(dP/dy), weights 1/sigma(ln Q)^2.
  double sw = 0, sx = 0, sy = 0;
  for (const DarcyPoint& p : pts) {
    const double w = std::pow(p.flux / p.error, 2);
    sw += w;
    sx += w * std::log(p.gradient);
    sy += w * std::log(p.flux);
  }
  const double xm = sx / sw, ym = sy / sw;
  double sxx = 0, sxy = 0;
  for (const DarcyPoint& p : pts) {
    const double w = std::pow(p.flux / p.error, 2);
    sxx += w * std::pow(std::log(p.gradient) - xm, 2);
    sxy += w * (std::log(p.gradient) - xm) * (std::log(p.flux) - ym);
  }
  if (!(sxx > 0)) throw ConfigError("darcy needs runs at different pressure gradients");
  const double slope = sxy / sxx, intercept = ym - slope * xm;
  double chi2 = 0;
  for (const DarcyPoint& p : pts) {
    const double w = std::pow(p.flux / p.error, 2);
    chi2 += w * std::pow(std::log(p.flux) - intercept - slope * std::log(p.gradient), 2);
  }
  const double dof = static_cast<double>(pts.size()) - 2.0;
  const double err = std::sqrt(1.0 / sxx) * (dof > 0 ? std::sqrt(std::max(1.0, chi2 / dof)) : 1.0);
  return {slope, err, intercept, dof > 0 ? chi2 / dof : 0.0};
}

}  // namespace clogsim::study
