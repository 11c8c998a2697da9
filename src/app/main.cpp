// clogsim: the command line. Subcommands only; the work lives in the library.
#include <omp.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/Bench.h"
#include "app/CliConfig.h"
#include "app/StudyCommands.h"
#include "core/Threads.h"
#include "io/Checkpoint.h"
#include "io/Config.h"
#include "io/OutputFiles.h"
#include "sim/Simulation.h"
#ifdef CLOGSIM_HAVE_RENDER  // CLOGSIM_RENDER=OFF builds the simulator alone
#include "RenderCommands.h"
#endif
#include "sim/StopSignal.h"
#include "vtkio/VtkColloidWriter.h"
#include "vtkio/VtkDepositWriter.h"
#include "vtkio/VtkFieldWriter.h"

namespace {

using namespace clogsim;

std::string defaultOutputDir(const std::vector<std::string>& configFiles) {
  const std::string stem =
      configFiles.empty() ? "default" : std::filesystem::path(configFiles.front()).stem().string();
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

// ---- restart (issue 6) ----
// Keys a restart may change: how long, how fast, how chatty, how often to checkpoint.
// Anything else would make the continuation a different run.
bool restartMayChange(const std::string& key) {
  return key == "run.steps" || key == "run.threads" || key == "run.progress" || key == "output.checkpoint_interval";
}

// "section.key = value" lines of a config, without unit comments.
std::vector<std::pair<std::string, std::string>> configLines(const Config& c) {
  std::vector<std::pair<std::string, std::string>> v;
  std::istringstream in(c.toToml());
  std::string line, section;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (line.front() == '[') {
      section = line.substr(1, line.find(']') - 1);
      continue;
    }
    const auto eq = line.find(" = ");
    const auto hash = line.find("  #");
    v.emplace_back(section + "." + line.substr(0, eq), line.substr(eq + 3, hash == std::string::npos ? hash : hash - eq - 3));
  }
  return v;
}

// The config of a continuation: the checkpoint's, then the command line on
// top; the command line may only change restartMayChange() keys.
Config restartConfig(const CheckpointData& d, const std::string& ckpt, const CommonOptions& o) {
  Config saved;
  saved.loadText(d.configToml, ckpt);
  Config c = saved;
  applyOptions(c, o);
  c.validate();
  const auto a = configLines(saved), b = configLines(c);
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (a[i].second != b[i].second && !restartMayChange(a[i].first))
      throw ConfigError("the command line sets " + b[i].first + " = " + b[i].second + " but checkpoint '" + ckpt +
                        "' was run with " + a[i].second + "; a restart may change only run.steps, run.threads, "
                        "run.progress and output.checkpoint_interval");
  configureThreads(c.run.threads);
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  ensureSpinWait(argv);
  // From the start, so that a SIGTERM during set-up also ends in a checkpoint after the first step.
  StopSignal::install();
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
  std::string restartArg;
  run->add_option("--restart", restartArg,
                  "continue the run in this folder from its newest checkpoint (or from this checkpoint file); "
                  "--set may change run.steps, run.threads, run.progress, output.checkpoint_interval");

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
  StudyCommands studyCommands(app, *measure);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  try {
#ifdef CLOGSIM_HAVE_RENDER
    if (renderCommands.chosen()) return renderCommands.run();
#endif
    if (studyCommands.chosen()) return studyCommands.run(argv);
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
      // ---- restart (issue 6): everything is checked before anything is written ----
      std::unique_ptr<Simulation> simPtr;
      Config config;
      if (!restartArg.empty()) {
        const std::string ckpt = Checkpoint::find(restartArg);
        const std::string runDir = std::filesystem::is_regular_file(restartArg)
                                       ? std::filesystem::path(ckpt).parent_path().parent_path().string()
                                       : restartArg;
        if (!outputDir.empty() && std::filesystem::weakly_canonical(outputDir) != std::filesystem::weakly_canonical(runDir))
          throw ConfigError("--restart continues in the run's own folder '" + runDir + "'; drop --output");
        outputDir = runDir;
        CheckpointData data = Checkpoint::read(ckpt);
        config = restartConfig(data, ckpt, runOpts);
        simPtr = std::make_unique<Simulation>(config, std::move(data));
      } else {
        config = resolveConfig(runOpts);
        if (outputDir.empty()) outputDir = defaultOutputDir(runOpts.configFiles);
        if (!overwrite && std::filesystem::exists(std::filesystem::path(outputDir) / "config.toml"))
          throw IoError("output folder '" + outputDir +
                        "' already holds a run; choose another --output or pass --overwrite");
        simPtr = std::make_unique<Simulation>(config);  // colloid insertion can still fail: before anything is written
        prepareOutputDirectory(outputDir);
        // A replaced run must not leave checkpoints or VTK files that a later --restart or ParaView would pick up.
        for (const char* old :
             {"checkpoints", "fields", "fields.pvd", "colloids", "colloids.pvd", "deposits", "deposits.pvd"})
          std::filesystem::remove_all(std::filesystem::path(outputDir) / old);
      }
      Simulation& sim = *simPtr;
      if (config.output.vtkInterval > 0) {
        sim.addHook(std::make_unique<VtkFieldWriter>(config));
        if (config.colloids.enabled()) {
          sim.addHook(std::make_unique<VtkColloidWriter>(config));
          sim.addHook(std::make_unique<VtkDepositWriter>(config));
        }
      }
      const bool showProgress =
          !quiet && (config.run.progress == ProgressMode::Always || progressFlag ||
                     (config.run.progress == ProgressMode::Auto && ::isatty(STDERR_FILENO)));
      const RunSummary s = sim.run(outputDir, showProgress);
      if (s.stoppedBySignal) {
        std::fprintf(stderr, "clogsim: stopped by signal %d at step %llu; checkpoint %s; continue with: clogsim run --restart %s\n",
                     s.stoppedBySignal, static_cast<unsigned long long>(sim.state().step), s.lastCheckpoint.c_str(),
                     outputDir.c_str());
        return 128 + s.stoppedBySignal;
      }
      if (!quiet) {
        std::printf("%s: %lld steps of %zu particles in %.1f s (%.1f M particle-steps/s)\n", outputDir.c_str(),
                    static_cast<long long>(s.steps), sim.state().solvent.size(), s.seconds,
                    s.particleStepsPerSecond / 1e6);
        if (config.box.walls() && config.solvent.bodyForce != 0.0 && s.steady)
          std::printf("viscosity from the Poiseuille fit: %.4f +- %.4f (analytic %.4f, %+.2f %%), wall slip %.4f / %.4f +- %.4f\n",
                      s.fit.viscosity, s.viscosityError, s.analyticViscosity,
                      100.0 * (s.fit.viscosity / s.analyticViscosity - 1.0), s.fit.slipLow, s.fit.slipHigh, s.slipError);
        const bool colloids = config.colloids.enabled(), vtk = config.output.vtkInterval > 0;
        std::printf("output: %s/{config.toml,timeseries.csv,profile.csv,summary.txt%s,checkpoints/%s%s}\n",
                    outputDir.c_str(), colloids && config.box.walls() ? ",coverage.csv" : "",
                    vtk ? ",fields.pvd,fields/" : "",
                    vtk && colloids ? ",colloids.pvd,colloids/,deposits.pvd,deposits/" : "");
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
