#include "io/ConfigFile.h"
#include "io/ConfigValidation.h"
#include "app/StudyCommands.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <toml++/toml.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <thread>

#include "app/CliConfig.h"
#include "io/Checkpoint.h"
#include "core/CsvTable.h"
#include "core/Files.h"
#include "sim/CleanReference.h"
#include "sim/ColloidVacf.h"
#include "sim/StopSignal.h"

extern char** environ;

namespace clogsim {
namespace fs = std::filesystem;

struct StudyCommands::Options {
  CLI::App* calibrate = nullptr;
  CLI::App* study = nullptr;
  CLI::App* darcy = nullptr;
  CLI::App* k0 = nullptr;
  // calibrate
  CommonOptions calOpts;
  std::string calOutput = "calibration.toml";
  int calColloids = 8;
  std::int64_t calWarmup = 2000, calSteps = 20000, calLags = 300;
  double tauDSeconds = 124.0;
  // study
  std::string studyFile, studyOutput;
  bool dryRun = false;
  // darcy
  std::vector<std::string> darcyRuns;
  std::string darcyOutput;
  // measure k0
  CommonOptions k0Opts;
};

namespace {

std::string fmt(double v, int digits = 4) {
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

// ---- calibrate -------------------------------------------------------------------

int calibrate(const CommonOptions& opts, const std::string& output, int colloids,
              std::int64_t warmup, std::int64_t steps, std::int64_t lags, double tauDSeconds) {
  Config c;
  applyOptions(c, opts);
  // A few discs far apart in the capillary at rest; walls repel, so none sticks.
  if (!c.colloids.enabled()) c.colloids.count = colloids;
  c.colloids.wall = WallMode::Repulsive;
  c.flow.meanVelocity = c.flow.peclet = 0.0;
  applySetting(c, "solvent.body_force=0");
  validate(c);
  if (tauDSeconds <= 0.0) throw ConfigError("--tau-d-seconds must be > 0");
  if (fs::exists(output) && fs::is_directory(output)) throw IoError("'" + output + "' is a folder, not a file");
  const VacfResult r = measureColloidVacf(c, warmup, steps, lags);
  if (!(r.D > 0.0))
    throw ConfigError("the measured D is " + fmt(r.D) + ": the VACF integral did not come out positive; "
                      "measure longer (--steps) or with more discs (--colloids)");
  const double sPerTime = tauDSeconds / r.tauD();
  const double mdDt = c.solvent.dt / c.colloids.mdSteps;
  std::ostringstream os;
  os << provenanceComment() << "# clogsim calibrate: the colloid VACF in the capillary (" << r.colloids
     << " discs, repulsive walls, no flow), " << steps << " collision steps after " << warmup << " warm-up,\n"
     << "# integrated to " << static_cast<double>(lags) * c.solvent.dt << " t0.\n"
     << "# D = " << fmt(r.D, 6) << " +- " << fmt(r.error, 2) << " a0^2/t0, R = " << r.radius
     << " a0, tau_D = R^2/D = " << fmt(r.tauD(), 5) << " t0, matched to " << tauDSeconds << " s;\n"
     << "# kinetic temperature of the discs " << fmt(r.kineticTemperature) << " kT.\n"
     << "# Load it after a preset: clogsim run -c preset.toml -c " << output << "\n"
     << "[flow]\ncolloid_diffusion = " << fmt(r.D, 8) << "  # a0^2/t0\n\n"
     << "[output]\nseconds_per_time = " << fmt(sPerTime, 8) << "  # s/t0\n";
  writeFileAtomic(output, os.str());
  std::printf("D = %.5g +- %.2g a0^2/t0 from %zu discs; tau_D = %.4g t0\n", r.D, r.error, r.colloids, r.tauD());
  std::printf("seconds per t0: %.4g s; per MD step (dt_MD = %g t0): %.4g s\n", sPerTime, mdDt, sPerTime * mdDt);
  std::printf("a run of 1e7 MD steps covers %.3g h; 10 h of experiment take %.3g MD steps\n",
              1e7 * mdDt * sPerTime / 3600.0, 36000.0 / (sPerTime * mdDt));
  std::printf("wrote %s\n", output.c_str());
  return 0;
}

// ---- study -----------------------------------------------------------------------

struct StudyRun {
  std::string name;
  std::vector<std::string> sets;
};

struct Study {
  std::string name;
  std::vector<std::string> configs;  // resolved paths
  std::vector<std::string> sets;
  std::vector<StudyRun> runs;
};

std::vector<std::string> stringArray(const toml::node_view<const toml::node>& v, const std::string& where) {
  std::vector<std::string> out;
  if (!v) return out;
  const toml::array* a = v.as_array();
  if (!a) throw ConfigError(where + " must be an array of strings");
  for (const toml::node& n : *a) {
    const auto s = n.value<std::string>();
    if (!s) throw ConfigError(where + " must be an array of strings");
    out.push_back(*s);
  }
  return out;
}

Study readStudy(const std::string& path) {
  if (!fs::is_regular_file(path)) throw ConfigError("study file '" + path + "' does not exist");
  toml::table root;
  try {
    root = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw ConfigError("study file '" + path + "' line " + std::to_string(e.source().begin.line) + ": " +
                      std::string(e.description()));
  }
  Study s;
  const toml::node_view<const toml::node> study = std::as_const(root)["study"];
  if (!study.as_table()) throw ConfigError("study file '" + path + "' has no [study] table");
  s.name = study["name"].value_or(fs::path(path).stem().string());
  const fs::path dir = fs::path(path).parent_path();
  for (const std::string& c : stringArray(study["config"], path + ": study.config"))
    s.configs.push_back((dir / c).lexically_normal().string());
  s.sets = stringArray(study["set"], path + ": study.set");
  const toml::array* runs = root["run"].as_array();
  if (!runs || runs->empty()) throw ConfigError("study file '" + path + "' has no [[run]] entries");
  for (std::size_t i = 0; i < runs->size(); ++i) {
    const toml::table* t = (*runs)[i].as_table();
    const std::string where = path + ": run " + std::to_string(i + 1);
    if (!t) throw ConfigError(where + " must be a table ([[run]])");
    StudyRun r;
    r.name = (*t)["name"].value_or(std::string());
    if (r.name.empty() || r.name.find('/') != std::string::npos || r.name[0] == '.')
      throw ConfigError(where + " needs a name that can be a folder (no '/', not starting with '.')");
    for (const StudyRun& other : s.runs)
      if (other.name == r.name) throw ConfigError(where + ": the name '" + r.name + "' is used twice");
    r.sets = stringArray(toml::node_view<const toml::node>(t->get("set")), where + ": set");
    s.runs.push_back(std::move(r));
  }
  // Every run's config must be valid before the first one starts.
  for (const StudyRun& r : s.runs) {
    Config c;
    CommonOptions o{s.configs, s.sets, -1};
    o.sets.insert(o.sets.end(), r.sets.begin(), r.sets.end());
    try {
      applyOptions(c, o);
      validate(c);
    } catch (const ConfigError& e) {
      throw ConfigError("study file '" + path + "', run '" + r.name + "': " + e.what());
    }
  }
  return s;
}

// Runs this program with `args`; forwards SIGINT/SIGTERM to it. Returns its exit
// code (128 + signal if it died of one), and the signal the driver received.
int spawnSelf(const std::vector<std::string>& args, int* received) {
  std::vector<char*> argv;
  std::string self = "/proc/self/exe";
  argv.push_back(self.data());
  std::vector<std::string> copy = args;
  for (std::string& a : copy) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawn(&pid, "/proc/self/exe", nullptr, nullptr, argv.data(), environ) != 0)
    throw IoError("cannot start a clogsim run");
  bool forwarded = false;
  for (;;) {
    int status = 0;
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) {
      if (WIFEXITED(status)) return WEXITSTATUS(status);
      return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    }
    if (const int sig = StopSignal::received(); sig && !forwarded) {
      ::kill(pid, SIGTERM);
      forwarded = true;
      *received = sig;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

int runStudy(const std::string& file, std::string outRoot, bool dryRun) {
  const Study s = readStudy(file);
  if (outRoot.empty()) outRoot = (fs::path("out") / s.name).string();
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::size_t finished = 0, ranNow = 0;
  auto status = [&](const StudyRun& r) {
    const fs::path dir = fs::path(outRoot) / r.name;
    if (fs::exists(dir / "summary.txt")) return std::string("finished");
    try {
      Checkpoint::find(dir.string());
      return std::string("stopped");
    } catch (const IoError&) {
      return std::string("new");
    }
  };
  std::fprintf(stderr, "study '%s': %zu runs into %s\n", s.name.c_str(), s.runs.size(), outRoot.c_str());
  if (dryRun) {
    for (const StudyRun& r : s.runs) {
      std::string sets;
      for (const std::string& x : r.sets) sets += " --set " + x;
      std::printf("%-12s %-9s%s\n", r.name.c_str(), status(r).c_str(), sets.c_str());
    }
    return 0;
  }
  fs::create_directories(outRoot);
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    const StudyRun& r = s.runs[i];
    const std::string dir = (fs::path(outRoot) / r.name).string();
    const std::string st = status(r);
    const double elapsed = std::chrono::duration<double>(Clock::now() - start).count();
    std::string eta;
    if (ranNow > 0)
      eta = ", about " + fmt(elapsed / static_cast<double>(ranNow) * static_cast<double>(s.runs.size() - i) / 60.0, 2) +
            " min left";
    if (st == "finished") {
      ++finished;
      std::fprintf(stderr, "study '%s': run %zu/%zu '%s' finished earlier: skipped\n", s.name.c_str(), i + 1,
                   s.runs.size(), r.name.c_str());
      continue;
    }
    std::vector<std::string> args;
    if (st == "stopped") {
      args = {"run", "--restart", dir, "--progress"};
    } else {
      args = {"run", "--output", dir, "--overwrite", "--progress"};
      for (const std::string& c : s.configs) args.insert(args.end(), {"--config", c});
      for (const std::string& x : s.sets) args.insert(args.end(), {"--set", x});
      for (const std::string& x : r.sets) args.insert(args.end(), {"--set", x});
    }
    std::fprintf(stderr, "study '%s': run %zu/%zu '%s' (%s)%s\n", s.name.c_str(), i + 1, s.runs.size(),
                 r.name.c_str(), st == "stopped" ? "continuing from its checkpoint" : "starting", eta.c_str());
    int received = 0;
    const int rc = spawnSelf(args, &received);
    if (received) {
      std::fprintf(stderr, "study '%s': stopped by signal %d during run '%s'; the same command continues it\n",
                   s.name.c_str(), received, r.name.c_str());
      return 128 + received;
    }
    if (rc != 0) {
      std::fprintf(stderr, "study '%s': run '%s' failed (exit %d); fix it and run the same command again\n",
                   s.name.c_str(), r.name.c_str(), rc);
      return rc;
    }
    ++ranNow;
    ++finished;
  }
  std::fprintf(stderr, "study '%s': all %zu runs finished (%zu now) in %.1f min\n", s.name.c_str(), finished,
               ranNow, std::chrono::duration<double>(Clock::now() - start).count() / 60.0);
  return 0;
}

// ---- darcy -----------------------------------------------------------------------

int darcy(const std::vector<std::string>& runs, const std::string& output) {
  if (runs.size() < 2) throw ConfigError("darcy needs at least two run folders (different gradients)");
  struct Point {
    std::string run;
    double gradient, flux, error;
  };
  std::vector<Point> pts;
  for (const std::string& dir : runs) {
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
    pts.push_back({dir, gradient, sum / static_cast<double>(n), err});
  }
  // Weighted least squares of ln Q = a + b ln(dP/dy), weights 1/sigma(ln Q)^2.
  double sw = 0, sx = 0, sy = 0;
  for (const Point& p : pts) {
    const double w = std::pow(p.flux / p.error, 2);
    sw += w;
    sx += w * std::log(p.gradient);
    sy += w * std::log(p.flux);
  }
  const double xm = sx / sw, ym = sy / sw;
  double sxx = 0, sxy = 0;
  for (const Point& p : pts) {
    const double w = std::pow(p.flux / p.error, 2);
    sxx += w * std::pow(std::log(p.gradient) - xm, 2);
    sxy += w * (std::log(p.gradient) - xm) * (std::log(p.flux) - ym);
  }
  if (!(sxx > 0)) throw ConfigError("darcy needs runs at different pressure gradients");
  const double slope = sxy / sxx, intercept = ym - slope * xm;
  double chi2 = 0;
  for (const Point& p : pts) {
    const double w = std::pow(p.flux / p.error, 2);
    chi2 += w * std::pow(std::log(p.flux) - intercept - slope * std::log(p.gradient), 2);
  }
  const double dof = static_cast<double>(pts.size()) - 2.0;
  const double err = std::sqrt(1.0 / sxx) * (dof > 0 ? std::sqrt(std::max(1.0, chi2 / dof)) : 1.0);
  std::ostringstream os;
  os << provenanceComment() << "# Darcy curve: steady flux against pressure gradient (mean after run.warmup)\n"
     << "# run: index of the run folder listed below; gradient: dP/dy = rho g, kT/a0^3; flux, flux_error: a0^2/t0; "
        "k = flux / gradient\n"
     << "# log-log slope " << fmt(slope, 5) << " +- " << fmt(err, 2) << " (weighted least squares, chi2/dof "
     << fmt(dof > 0 ? chi2 / dof : 0.0, 3) << ")\n";
  for (std::size_t i = 0; i < pts.size(); ++i) os << "# run " << i << ": " << pts[i].run << "\n";
  os << "run,gradient,flux,flux_error,k\n";
  std::printf("%-40s %12s %12s %10s %12s\n", "run", "dP/dy", "flux", "error", "flux/(dP/dy)");
  std::printf("%-40s %12s %12s %10s %12s\n", "", "kT/a0^3", "a0^2/t0", "a0^2/t0", "a0^5/(kT t0)");
  for (const Point& p : pts) {
    std::printf("%-40s %12.5g %12.5g %10.2g %12.5g\n", p.run.c_str(), p.gradient, p.flux, p.error,
                p.flux / p.gradient);
    os << (&p - pts.data()) << "," << p.gradient << "," << p.flux << "," << p.error << "," << p.flux / p.gradient << "\n";
  }
  std::printf("log-log slope: %.4f +- %.4f (Darcy: 1; chi2/dof %.3g; flux errors from blocks of 2 tau)\n", slope, err, dof > 0 ? chi2 / dof : 0.0);
  if (!output.empty()) {
    writeFileAtomic(output, os.str());
    std::printf("wrote %s\n", output.c_str());
  }
  return 0;
}

}  // namespace

StudyCommands::StudyCommands(CLI::App& app, CLI::App& measure) : o_(std::make_unique<Options>()) {
  Options& o = *o_;
  o.calibrate = app.add_subcommand(
      "calibrate", "measure the colloid VACF in the capillary and write the time mapping (D, seconds per t0)");
  addConfigOptions(o.calibrate, o.calOpts);
  o.calibrate->add_option("-o,--output", o.calOutput, "config fragment to write (load it with a second --config)")
      ->capture_default_str();
  o.calibrate->add_option("--colloids", o.calColloids, "discs measured at once, unless the config sets colloids")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  o.calibrate->add_option("--warmup", o.calWarmup, "collision steps before sampling")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  o.calibrate->add_option("-n,--steps", o.calSteps, "sampled collision steps")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  o.calibrate->add_option("--lags", o.calLags, "VACF lags integrated, collision steps")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  o.calibrate->add_option("--tau-d-seconds", o.tauDSeconds, "physical tau_D = R^2/D, s (SPEC: 124 s)")
      ->capture_default_str();

  o.study = app.add_subcommand("study", "run every run of a study file in turn; resumes where it stopped");
  o.study->add_option("file", o.studyFile, "study file (pipelines/study/*.toml)")->required();
  o.study->add_option("-o,--output", o.studyOutput, "folder of the study's runs (default out/<study name>)");
  o.study->add_flag("--dry-run", o.dryRun, "list the runs and their state without running");

  o.darcy = app.add_subcommand("darcy", "steady flux against pressure gradient of run folders, log-log slope");
  o.darcy->add_option("runs", o.darcyRuns, "run folders at different gradients")->required();
  o.darcy->add_option("-o,--output", o.darcyOutput, "CSV to write (run, gradient, flux, error, k)");

  o.k0 = measure.add_subcommand("k0", "the clean-channel mean velocity k0 of a config (flow.k0 = reference)");
  addConfigOptions(o.k0, o.k0Opts);
}

StudyCommands::~StudyCommands() = default;

bool StudyCommands::chosen() const { return *o_->calibrate || *o_->study || *o_->darcy || *o_->k0; }

int StudyCommands::run() {
  Options& o = *o_;
  if (*o.calibrate) {
    resolveConfig(o.calOpts);  // thread set-up and early errors
    return calibrate(o.calOpts, o.calOutput, o.calColloids, o.calWarmup, o.calSteps, o.calLags,
                     o.tauDSeconds);
  }
  if (*o.study) return runStudy(o.studyFile, o.studyOutput, o.dryRun);
  if (*o.darcy) return darcy(o.darcyRuns, o.darcyOutput);
  if (*o.k0) {
    Config c = resolveConfig(o.k0Opts);
    if (c.flow.k0 == K0Source::Analytic) c.flow.k0 = K0Source::Reference;
    validate(c);
    const CleanFlow k = cleanChannelFlow(c, ::isatty(STDERR_FILENO));
    std::printf("k0 = %.6g +- %.2g a0/t0 (%s, %lld steps; analytic slit %.6g)\n", k.k0, k.error, k.source,
                static_cast<long long>(k.steps), driving(c).meanVelocity);
    std::printf("use: --set flow.k0=given --set flow.k0_value=%.8g\n", k.k0);
    return 0;
  }
  return 0;
}

}  // namespace clogsim
