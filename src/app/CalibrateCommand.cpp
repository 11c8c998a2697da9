// clogsim calibrate: the colloid VACF in the capillary (a few discs,
// repulsive walls, no flow) and the time mapping it gives (D, seconds per t0)
// as a config fragment that later runs load with a second --config.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <sstream>

#include "app/CliConfig.h"
#include "app/Command.h"
#include "core/CliChecks.h"
#include "core/Files.h"
#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"
#include "sim/ColloidVacf.h"
#include "sim/Config.h"
#include "core/Format.h"

namespace clogsim {
namespace {
namespace fs = std::filesystem;

/// Disc area / box area above which calibrate warns that the discs will
/// meet, and the fraction of the count it suggests instead.
constexpr double kCrowdedFraction = 0.02, kDiluteFraction = 0.01;

// D is one disc's: discs that meet stick together in the pair well and
// diffuse as clusters. A preset for runs (4 % area fraction) is far too
// crowded for that; say so before the long measurement, with a count that
// covers kDiluteFraction of the box.
void warnIfCrowded(const Config& c) {
  if (c.box.threeD()) {
    const double sphere = std::numbers::pi * std::pow(c.colloids.diameter, 3) / 6.0;
    const double fraction = static_cast<double>(colloidCount(c)) * sphere / c.box.cells();
    if (fraction > kCrowdedFraction)
      std::fprintf(stderr, "clogsim calibrate: warning: the spheres fill %.2g %% of the slot: in the pair well they "
                           "meet and stick, and the D measured is a cluster's; measure a few far apart, e.g. --set "
                           "colloids.count=%d\n", 100.0 * fraction,
                   std::max(1, static_cast<int>(kDiluteFraction * c.box.cells() / sphere)));
    return;
  }
  const double discArea = std::numbers::pi * c.colloids.diameter * c.colloids.diameter / 4.0;
  const double n = static_cast<double>(colloidCount(c)), fraction = n * discArea / c.box.area();
  if (fraction <= kCrowdedFraction) return;
  const int dilute = std::max(1, static_cast<int>(kDiluteFraction * c.box.area() / discArea));
  std::fprintf(stderr,
               "clogsim calibrate: warning: the config puts %.0f discs in the box (%.2g %% of its area): in the "
               "pair well (eps_cc = %g kT) they meet and stick in clusters, and the D measured is a cluster's, too "
               "low; for one disc's D measure a few far apart, e.g. --set colloids.count=%d\n",
               n, 100.0 * fraction, c.colloids.epsCC, dilute);
}

int calibrate(const CommonOptions& opts, const std::string& output, int colloids,
              std::int64_t warmup, std::int64_t steps, std::int64_t lags, double tauDSeconds) {
  Config c;
  applyOptions(c, opts);
  // A few discs far apart in the capillary at rest; walls repel, so none sticks.
  if (!c.colloids.enabled()) c.colloids.count = colloids;
  warnIfCrowded(c);
  c.colloids.wall = WallMode::Repulsive;
  c.flow.meanVelocity = c.flow.peclet = 0.0;
  applySetting(c, "solvent.body_force=0");
  validate(c);
  if (tauDSeconds <= 0.0) throw ConfigError("--tau-d-seconds must be > 0");
  if (fs::exists(output) && fs::is_directory(output)) throw IoError("'" + output + "' is a folder, not a file");
  const VacfResult r = measureColloidVacf(c, warmup, steps, lags);
  if (!(r.D > 0.0))
    throw ConfigError("the measured D is " + significant(r.D) + ": the VACF integral did not come out positive; "
                      "measure longer (--steps) or with more discs (--colloids)");
  const double sPerTime = tauDSeconds / r.tauD();
  const char* noun = c.box.threeD() ? "spheres" : "discs";
  const double mdDt = c.solvent.dt / c.colloids.mdSteps;
  std::ostringstream os;
  os << provenanceComment() << "# clogsim calibrate: the colloid VACF in the capillary (" << r.colloids
     << " " << noun << ", repulsive walls, no flow), " << steps << " collision steps after " << warmup << " warm-up,\n"
     << "# integrated to " << static_cast<double>(lags) * c.solvent.dt << " t0.\n"
     << "# D = " << significant(r.D, 6) << " +- " << significant(r.error, 2) << " a0^2/t0, R = " << r.radius
     << " a0, tau_D = R^2/D = " << significant(r.tauD(), 5) << " t0, matched to " << tauDSeconds << " s;\n"
     << "# kinetic temperature of the discs " << significant(r.kineticTemperature) << " kT.\n"
     << "# Load it after a preset: clogsim run -c preset.toml -c " << output << "\n"
     << "[flow]\ncolloid_diffusion = " << significant(r.D, 8) << "  # a0^2/t0\n\n"
     << "[output]\nseconds_per_time = " << significant(sPerTime, 8) << "  # s/t0\n";
  writeFileAtomic(output, os.str());
  std::printf("D = %.5g +- %.2g a0^2/t0 from %zu %s; tau_D = %.4g t0\n", r.D, r.error, r.colloids, noun, r.tauD());
  std::printf("seconds per t0: %.4g s; per MD step (dt_MD = %g t0): %.4g s\n", sPerTime, mdDt, sPerTime * mdDt);
  std::printf("a run of 1e7 MD steps covers %.3g h; 10 h of experiment take %.3g MD steps\n",
              1e7 * mdDt * sPerTime / 3600.0, 36000.0 / (sPerTime * mdDt));
  std::printf("wrote %s\n", output.c_str());
  return 0;
}

class CalibrateCommand : public Command {
 public:
  explicit CalibrateCommand(CLI::App& app) {
    cmd_ = app.add_subcommand(
        "calibrate", "measure the colloid VACF in the capillary and write the time mapping (D, seconds per t0)");
    addConfigOptions(cmd_, opts_);
    cmd_->add_option("-o,--output", output_, "config fragment to write (load it with a second --config)")
        ->capture_default_str();
    cmd_->add_option("--colloids", colloids_, "discs measured at once, unless the config sets colloids")
        ->check(cli::numberIn(1, 1000))
        ->capture_default_str();
    cmd_->add_option("--warmup", warmup_, "collision steps before sampling")
        ->check(cli::nonNegative())
        ->capture_default_str();
    cmd_->add_option("-n,--steps", steps_, "sampled collision steps")
        ->check(cli::positive())
        ->capture_default_str();
    cmd_->add_option("--lags", lags_, "VACF lags integrated, collision steps")
        ->check(cli::positive())
        ->capture_default_str();
    cmd_->add_option("--tau-d-seconds", tauDSeconds_, "physical tau_D = R^2/D, s (the experiment: 124 s)")
        ->capture_default_str();
  }
  bool chosen() const override { return cmd_->parsed(); }
  int run() override {
    opts_.sets.push_back("flow.k0=analytic");  // no flow here: a preset's k0 source does not matter
    resolveConfig(opts_);  // thread set-up and early errors
    return calibrate(opts_, output_, colloids_, warmup_, steps_, lags_, tauDSeconds_);
  }

 private:
  CLI::App* cmd_;
  CommonOptions opts_;
  std::string output_ = "calibration.toml";
  int colloids_ = 8;
  std::int64_t warmup_ = 2000, steps_ = 20000, lags_ = 300;
  double tauDSeconds_ = 124.0;
};

}  // namespace

std::unique_ptr<Command> makeCalibrateCommand(CLI::App& app) { return std::make_unique<CalibrateCommand>(app); }

}  // namespace clogsim
