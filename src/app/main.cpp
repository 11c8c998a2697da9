// clogsim: the command line. Subcommands only; the work lives in the library.
#include <omp.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "app/Bench.h"
#include "core/Threads.h"
#include "io/Config.h"
#include "io/OutputFiles.h"
#include "sim/Simulation.h"
#ifdef CLOGSIM_HAVE_RENDER  // CLOGSIM_RENDER=OFF builds the simulator alone
#include "RenderCommands.h"
#endif

namespace {

using namespace clogsim;

struct CommonOptions {
  std::string configFile;
  std::vector<std::string> sets;
  int threads = -1;
};

void addConfigOptions(CLI::App* app, CommonOptions& o) {
  app->add_option("-c,--config", o.configFile, "TOML config file (every key: clogsim keys)");
  app->add_option("-s,--set", o.sets, "override a config key: section.key=value (repeatable)");
  app->add_option("-t,--threads", o.threads, "OpenMP threads (default: run.threads, else all cores)")
      ->check(CLI::NonNegativeNumber);
}

// Config file, then --set overrides, then validation: nothing is written before this succeeds.
Config resolveConfig(const CommonOptions& o) {
  Config c;
  if (!o.configFile.empty()) c.loadFile(o.configFile);
  for (const std::string& s : o.sets) c.set(s);
  if (o.threads >= 0) c.run.threads = o.threads;
  c.validate();
  configureThreads(c.run.threads);
  return c;
}

std::string defaultOutputDir(const std::string& configFile) {
  const std::string stem = configFile.empty() ? "default" : std::filesystem::path(configFile).stem().string();
  return (std::filesystem::path("out") / stem).string();
}

// libgomp reads its spin-wait budget only at start-up. Its default lets the
// two threads fall asleep between the three phases of an SRD step and costs
// about 20 % on 2 cores, so unless the user chose a wait policy we restart
// once with a longer spin (GOMP_SPINCOUNT: iterations before sleeping).
void ensureSpinWait(char** argv) {
  if (std::getenv("GOMP_SPINCOUNT") || std::getenv("OMP_WAIT_POLICY") || std::getenv("CLOGSIM_NO_REEXEC")) return;
  ::setenv("GOMP_SPINCOUNT", "10000000", 1);
  ::setenv("CLOGSIM_NO_REEXEC", "1", 1);
  ::execv("/proc/self/exe", argv);  // returns only on failure: then carry on as we are
}

}  // namespace

int main(int argc, char** argv) {
  ensureSpinWait(argv);
  CLI::App app{"clogsim: SRD-MD simulation of colloidal asphaltene deposition in capillary flow"};
  app.set_version_flag("-V,--version", versionString());
  app.require_subcommand(1);

  // run
  CommonOptions runOpts;
  std::string outputDir;
  bool overwrite = false, progressFlag = false, quiet = false;
  CLI::App* run = app.add_subcommand("run", "run a simulation into an output folder");
  addConfigOptions(run, runOpts);
  run->add_option("-o,--output", outputDir, "output folder (default: out/<config name>)");
  run->add_flag("--overwrite", overwrite, "replace the files of an earlier run in the output folder");
  run->add_flag("--progress", progressFlag, "print progress even when stderr is not a terminal");
  run->add_flag("-q,--quiet", quiet, "no progress and no summary");

  // keys
  CLI::App* keys = app.add_subcommand("keys", "list every config key with its unit and default");

  // bench
  CLI::App* bench = app.add_subcommand("bench", "benchmarks that print speed and memory figures");
  bench->require_subcommand(1);
  CommonOptions benchOpts;
  BenchOptions benchParams;
  CLI::App* benchSrdCmd = bench->add_subcommand("srd", "SRD solvent: particle-steps/s and bytes per particle");
  addConfigOptions(benchSrdCmd, benchOpts);
  benchSrdCmd->add_option("-n,--steps", benchParams.steps, "timed steps")->check(CLI::PositiveNumber);
  benchSrdCmd->add_option("--warmup", benchParams.warmup, "untimed steps before timing")
      ->check(CLI::NonNegativeNumber);

  CLI::App* benchColloidsCmd =
      bench->add_subcommand("colloids", "SRD-MD with colloids (4 % area fraction unless set): MD steps/s");
  addConfigOptions(benchColloidsCmd, benchOpts);
  benchColloidsCmd->add_option("-n,--steps", benchParams.steps, "timed collision steps")->check(CLI::PositiveNumber);
  benchColloidsCmd->add_option("--warmup", benchParams.warmup, "untimed collision steps before timing")
      ->check(CLI::NonNegativeNumber);

  // measure
  CLI::App* measure = app.add_subcommand("measure", "measurements that print a table");
  measure->require_subcommand(1);
  CommonOptions measureOpts;
  std::int64_t vacfWarmup = 2000, vacfSteps = 20000, vacfLags = 300;
  CLI::App* vacfCmd = measure->add_subcommand(
      "vacf", "velocity autocorrelation and diffusion coefficient of colloids (one disc unless set)");
  addConfigOptions(vacfCmd, measureOpts);
  vacfCmd->add_option("--warmup", vacfWarmup, "collision steps before sampling")->check(CLI::NonNegativeNumber);
  vacfCmd->add_option("-n,--steps", vacfSteps, "sampled collision steps")->check(CLI::PositiveNumber);
  vacfCmd->add_option("--lags", vacfLags, "lags of the VACF, in collision steps")->check(CLI::PositiveNumber);

  CommonOptions potentialOpts;
  CLI::App* potentialCmd = measure->add_subcommand(
      "potential", "the colloid pair potential for eps_cc = 2, 5, 10, 20, 50 kT as CSV");
  addConfigOptions(potentialCmd, potentialOpts);

#ifdef CLOGSIM_HAVE_RENDER
  render::RenderCommands renderCommands(app, *bench);
#endif

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  try {
#ifdef CLOGSIM_HAVE_RENDER
    if (renderCommands.chosen()) return renderCommands.run();
#endif
    if (*keys) {
      for (const std::string& line : Config::describeKeys()) std::printf("%s\n", line.c_str());
      return 0;
    }
    if (*benchColloidsCmd) return benchColloids(resolveConfig(benchOpts), benchParams);
    if (*potentialCmd) return measurePotential(resolveConfig(potentialOpts));
    if (*vacfCmd) return measureVacf(resolveConfig(measureOpts), vacfWarmup, vacfSteps, vacfLags);
    if (*benchSrdCmd) {
      return benchSrd(resolveConfig(benchOpts), benchParams);
    }
    if (*run) {
      const Config config = resolveConfig(runOpts);
      if (outputDir.empty()) outputDir = defaultOutputDir(runOpts.configFile);
      if (!overwrite && std::filesystem::exists(std::filesystem::path(outputDir) / "config.toml"))
        throw IoError("output folder '" + outputDir +
                      "' already holds a run; choose another --output or pass --overwrite");
      Simulation sim(config);  // colloid insertion can still fail: before anything is written
      prepareOutputDirectory(outputDir);
      const bool showProgress =
          !quiet && (config.run.progress == ProgressMode::Always || progressFlag ||
                     (config.run.progress == ProgressMode::Auto && ::isatty(STDERR_FILENO)));
      const RunSummary s = sim.run(outputDir, showProgress);
      if (!quiet) {
        std::printf("%s: %lld steps of %zu particles in %.1f s (%.1f M particle-steps/s)\n", outputDir.c_str(),
                    static_cast<long long>(s.steps), sim.state().solvent.size(), s.seconds,
                    s.particleStepsPerSecond / 1e6);
        if (config.box.walls() && config.solvent.bodyForce != 0.0 && s.steady)
          std::printf("viscosity from the Poiseuille fit: %.4f +- %.4f (analytic %.4f, %+.2f %%), wall slip %.4f / %.4f +- %.4f\n",
                      s.fit.viscosity, s.viscosityError, s.analyticViscosity,
                      100.0 * (s.fit.viscosity / s.analyticViscosity - 1.0), s.fit.slipLow, s.fit.slipHigh, s.slipError);
        std::printf("output: %s/{config.toml,timeseries.csv,profile.csv,summary.txt}\n", outputDir.c_str());
      }
      return 0;
    }
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "clogsim: error: %s\n", e.what());
    return 2;
  } catch (const IoError& e) {
    std::fprintf(stderr, "clogsim: error: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "clogsim: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
