// clogsim: the command line. Subcommands only; the work lives in the library.
#include <omp.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "io/ConfigFile.h"
#include "io/ConfigKeys.h"
#include "io/ConfigValidation.h"
#include "app/Bench.h"
#include "app/CliConfig.h"
#include "app/StudyCommands.h"
#include "core/Threads.h"
#include "io/Checkpoint.h"
#include "sim/Config.h"
#include "core/Files.h"
#include "io/StateDigest.h"
#include "sim/Simulation.h"
#ifdef CLOGSIM_HAVE_RENDER  // CLOGSIM_RENDER=OFF builds the simulator alone
#include "FrameWriter.h"
#include "RenderCommands.h"
#endif
#include "sim/StopSignal.h"
#include "vtkio/VtkColloidWriter.h"
#include "vtkio/VtkDepositWriter.h"
#include "study/ExperimentLog.h"
#include "study/Matching.h"
#include "study/PhysicalUnits.h"
#include "study/UnitsReport.h"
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
// Keys a restart may change: how long, how fast, how chatty, how often to
// checkpoint, which frames to draw. Anything else would make the continuation a different run.
bool restartMayChange(const std::string& key) {
  return key == "run.steps" || key == "run.threads" || key == "run.progress" || key == "output.checkpoint_interval" ||
         key == "output.frame_interval" || key == "output.frame_view";
}

// "section.key = value" lines of a config, without unit comments.
std::vector<std::pair<std::string, std::string>> configLines(const Config& c) {
  std::vector<std::pair<std::string, std::string>> v;
  std::istringstream in(toToml(c));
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
  loadConfigText(saved, d.configToml, ckpt);
  Config c = saved;
  applyOptions(c, o);
  validate(c);
  const auto a = configLines(saved), b = configLines(c);
  for (std::size_t i = 0; i < a.size() && i < b.size(); ++i)
    if (a[i].second != b[i].second && !restartMayChange(a[i].first))
      throw ConfigError("the command line sets " + b[i].first + " = " + b[i].second + " but checkpoint '" + ckpt +
                        "' was run with " + a[i].second + "; a restart may change only run.steps, run.threads, "
                        "run.progress, output.checkpoint_interval and output.frame_*");
  configureThreads(c.run.threads);
  return c;
}

// Frames during the run are drawn by the render library (issue 5).
void requireFrameRendering(const Config& c) {
#ifndef CLOGSIM_HAVE_RENDER
  if (c.output.frameInterval > 0)
    throw ConfigError("output.frame_interval needs a build with rendering (CLOGSIM_RENDER=ON); set it to 0");
#else
  (void)c;
#endif
}

// ---- units and compare (issue 4) ----
// Numbers are taken as text and checked here, so that a bad one is a single
// "clogsim: error:" line like every other input error.
double numberOption(const std::string& option, const std::string& text, const std::string& unit,
                    bool positive) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  const std::string what = option + (unit.empty() ? "" : " (" + unit + ")");
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw ConfigError(what + " must be a number, got '" + text + "'");
  if (positive && !(v > 0.0)) throw ConfigError(what + " must be > 0, got '" + text + "'");
  return v;
}

struct UnitsOptions {
  std::string flowRate = "5", depth = "50", width = "500", length = "100", radius = "3", viscosity = "1e-3",
              temperature = "298", density = "1000";
  std::string diffusion, radiusSim = "1.5", dtMd = "0.01", steps = "1e7", writeUnits;
  bool json = false, csv = false, measured = false;
};

int runUnits(const UnitsOptions& o) {
  study::ExperimentInputs in;
  in.flowRate = numberOption("--flow-rate", o.flowRate, "uL/min", true) * 1e-9 / 60.0;
  in.slotDepth = numberOption("--depth", o.depth, "um", true) * 1e-6;
  in.slotWidth = numberOption("--width", o.width, "um", true) * 1e-6;
  in.length = numberOption("--length", o.length, "mm", true) * 1e-3;
  in.colloidRadius = numberOption("--radius", o.radius, "um", true) * 1e-6;
  in.viscosity = numberOption("--viscosity", o.viscosity, "Pa s", true);
  in.temperature = numberOption("--temperature", o.temperature, "K", true);
  in.density = numberOption("--density", o.density, "kg/m^3", true);
  study::RunLength runLength;
  runLength.dtMd = numberOption("--dt-md", o.dtMd, "t0", true);
  runLength.steps = numberOption("--steps", o.steps, "MD steps", true);
  const double rSim = numberOption("--radius-sim", o.radiusSim, "a0", true);
  std::optional<study::TimeMapping> mapping;
  if (!o.diffusion.empty())
    mapping = study::TimeMapping::fromDiffusion(numberOption("--diffusion", o.diffusion, "a0^2/t0", true),
                                                rSim, study::computeScales(in).diffusionTime,
                                                o.measured ? "measured VACF" : "given");
  if (!o.writeUnits.empty() && !mapping)
    throw ConfigError("--write-units needs --diffusion (the simulated D)");
  const std::vector<study::UnitsRow> rows = study::unitsRows(in, mapping, runLength);
  if (!o.writeUnits.empty()) mapping->writeFile(o.writeUnits);
  const std::string text = o.json  ? study::formatJson(rows)
                           : o.csv ? study::formatCsv(rows)
                                   : study::formatText(rows);
  std::fputs(text.c_str(), stdout);
  return 0;
}

struct CompareOptions {
  std::string log, secondsPerTime, referenceTime = "0", baselineSamples = "1", minOverlap = "1", minSamples = "3",
      output, logCsv;
  std::vector<std::string> runs;
};

int wholeOption(const std::string& option, const std::string& text) {
  const double v = numberOption(option, text, "", true);
  if (v != std::floor(v) || v > 1e9)
    throw ConfigError(option + " must be a whole number >= 1, got '" + text + "'");
  return static_cast<int>(v);
}

int runCompare(const CompareOptions& o) {
  study::MatchOptions m;
  m.minOverlapHours = numberOption("--min-overlap", o.minOverlap, "h", false);
  if (m.minOverlapHours < 0.0)
    throw ConfigError("--min-overlap (h) must be >= 0, got '" + o.minOverlap + "'");
  m.minSamples = wholeOption("--min-samples", o.minSamples);
  const int baseline = wholeOption("--baseline-samples", o.baselineSamples);
  const double spt =
      o.secondsPerTime.empty() ? 0.0 : numberOption("--seconds-per-time", o.secondsPerTime, "s/t0", true);
  const double reference = numberOption("--reference-time", o.referenceTime, "t0", false);
  if (reference < 0.0) throw ConfigError("--reference-time (t0) must be >= 0, got '" + o.referenceTime + "'");
  const study::ExperimentLog log = study::ExperimentLog::read(o.log, baseline);
  std::vector<study::SimulationRun> runs;
  for (const std::string& dir : o.runs) runs.push_back(study::SimulationRun::load(dir, spt, reference));
  const std::vector<study::MatchResult> ranking = study::rankRuns(log, runs, m);
  if (!o.output.empty()) writeFileAtomic(o.output, study::rankingCsv(log, ranking, runs, m));
  if (!o.logCsv.empty()) {
    // The log as k/k0 against hours, for `clogsim plot series RUN --x time_h --y k_over_k0 --overlay`.
    std::ostringstream os;
    os.precision(8);
    os << provenanceComment() << "# k/k0 of the laboratory log '" << o.log
       << "' (constant flow rate: (dP0/Q0) / (dP/Q), dP0/Q0 from the first " << log.baselineSamples
       << " sample(s))\n# time_h: h; k_over_k0: 1\ntime_h,k_over_k0\n";
    for (std::size_t i = 0; i < log.size(); ++i) os << log.time[i] / 3600.0 << "," << log.kOverK0[i] << "\n";
    writeFileAtomic(o.logCsv, os.str());
  }
  std::fputs(study::rankingText(log, ranking, runs, m).c_str(), stdout);
  if (!study::bestEps(ranking, runs)) {
    std::fprintf(stderr, "clogsim: error: no run overlaps '%s' by %g h with %d samples\n", o.log.c_str(),
                 m.minOverlapHours, m.minSamples);
    return 4;
  }
  return 0;
}

// units.toml of a run folder (study/PhysicalUnits.h): the time mapping the
// config states (output.seconds_per_time, with flow.colloid_diffusion when
// known), so that `clogsim compare` and the plots put the run in hours.
void writeRunUnits(const Config& c, const std::string& dir) {
  if (c.output.secondsPerTime <= 0.0) return;
  study::TimeMapping m;
  m.secondsPerTime = c.output.secondsPerTime;
  m.rSim = 0.5 * c.colloids.diameter;
  m.dSim = c.flow.colloidDiffusion > 0.0 ? c.flow.colloidDiffusion : std::nan("");
  m.tauDSim = m.rSim * m.rSim / m.dSim;
  m.tauDSeconds = m.tauDSim * m.secondsPerTime;
  m.source = c.flow.colloidDiffusion > 0.0 ? "given (config: output.seconds_per_time, flow.colloid_diffusion)"
                                           : "given (config: output.seconds_per_time)";
  m.writeFile((std::filesystem::path(dir) / "units.toml").string());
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

  // inspect
  std::string inspectArg;
  CLI::App* inspectCmd = app.add_subcommand(
      "inspect", "what a checkpoint holds: step, particle counts and the digest of the state");
  inspectCmd->add_option("checkpoint", inspectArg, "checkpoint file, or a run folder (its newest checkpoint)")
      ->required();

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

  // units (issue 4)
  UnitsOptions unitsOpts;
  CLI::App* unitsCmd = app.add_subcommand(
      "units",
      "the experiment's scales (SPEC section 2) and, with --diffusion, seconds per t0 (SPEC section 3)");
  unitsCmd->add_option("--flow-rate", unitsOpts.flowRate, "flow rate Q, uL/min")->capture_default_str()
      ->type_name("NUMBER");
  unitsCmd->add_option("--depth", unitsOpts.depth, "slot depth 2a, um")->capture_default_str()
      ->type_name("NUMBER");
  unitsCmd->add_option("--width", unitsOpts.width, "slot width 2b, um")->capture_default_str()
      ->type_name("NUMBER");
  unitsCmd->add_option("--length", unitsOpts.length, "capillary length, mm")->capture_default_str()
      ->type_name("NUMBER");
  unitsCmd->add_option("--radius", unitsOpts.radius, "colloid radius R, um")->capture_default_str()
      ->type_name("NUMBER");
  unitsCmd->add_option("--viscosity", unitsOpts.viscosity, "solvent viscosity eta, Pa s")
      ->capture_default_str()
      ->type_name("NUMBER");
  unitsCmd->add_option("--temperature", unitsOpts.temperature, "temperature T, K")->capture_default_str()
      ->type_name("NUMBER");
  unitsCmd->add_option("--density", unitsOpts.density, "solvent density rho, kg/m^3")->capture_default_str()
      ->type_name("NUMBER");
  unitsCmd->add_option(
      "--diffusion", unitsOpts.diffusion,
      "simulated colloid self-diffusion D_sim, a0^2/t0 (clogsim measure vacf): adds the time mapping")
      ->type_name("NUMBER");
  unitsCmd->add_option("--radius-sim", unitsOpts.radiusSim, "simulated colloid radius, a0")
      ->capture_default_str()
      ->type_name("NUMBER");
  unitsCmd->add_option("--dt-md", unitsOpts.dtMd, "MD time step, t0")->capture_default_str()
      ->type_name("NUMBER");
  unitsCmd->add_option("--steps", unitsOpts.steps, "MD steps of a run, for its duration in hours")
      ->capture_default_str()
      ->type_name("NUMBER");
  unitsCmd->add_flag("--measured", unitsOpts.measured,
                     "D_sim was measured from the VACF (recorded as the source)");
  unitsCmd->add_option("--write-units", unitsOpts.writeUnits,
                       "also write the time mapping to this units.toml (needs --diffusion)");
  CLI::Option* unitsJson = unitsCmd->add_flag("--json", unitsOpts.json, "print JSON instead of a table");
  unitsCmd->add_flag("--csv", unitsOpts.csv, "print CSV instead of a table")->excludes(unitsJson);

  // compare (issue 4)
  CompareOptions compareOpts;
  CLI::App* compareCmd = app.add_subcommand(
      "compare", "rank runs by the RMS distance of their k/k0(t) from a laboratory log; the best eps_cc");
  compareCmd
      ->add_option("--log", compareOpts.log,
                   "experiment log CSV: time_<s|min|h>, dp_<Pa|kPa|psi|bar>, "
                   "q_<uL_min|uL_h|mL_min|mL_h|m3_s> (src/study/ExperimentLog.h)")
      ->required();
  compareCmd->add_option("runs", compareOpts.runs, "run folders (timeseries.csv, config.toml, units.toml)")
      ->required();
  compareCmd->add_option("--seconds-per-time", compareOpts.secondsPerTime,
                         "s per t0 for runs with neither a time_h column nor units.toml")
      ->type_name("NUMBER");
  compareCmd
      ->add_option("--reference-time", compareOpts.referenceTime,
                   "runs without k_over_k0: v0 = mean_vy of the first row at or after this time, t0")
      ->type_name("NUMBER")
      ->capture_default_str();
  compareCmd
      ->add_option("--baseline-samples", compareOpts.baselineSamples,
                   "dP0/Q0 = mean of dP/Q over this many first samples of the log")
      ->capture_default_str()
      ->type_name("NUMBER");
  compareCmd
      ->add_option("--min-overlap", compareOpts.minOverlap,
                   "shortest overlap of run and log that is ranked, h")
      ->capture_default_str()
      ->type_name("NUMBER");
  compareCmd
      ->add_option("--min-samples", compareOpts.minSamples,
                   "fewest log samples in the overlap that are ranked")
      ->capture_default_str()
      ->type_name("NUMBER");
  compareCmd->add_option("-o,--output", compareOpts.output, "also write the ranking as CSV to this file");
  compareCmd->add_option("--log-csv", compareOpts.logCsv,
                         "also write the log as time_h,k_over_k0 (an overlay for clogsim plot series)");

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
    if (studyCommands.chosen()) return studyCommands.run();
    if (*unitsCmd) return runUnits(unitsOpts);
    if (*compareCmd) return runCompare(compareOpts);
    if (*inspectCmd) {
      const std::string path = Checkpoint::find(inspectArg);
      const CheckpointData d = Checkpoint::read(path);
      std::printf("checkpoint: %s\nwritten by: %s\nstep: %llu\nsolvent particles: %zu\ncolloids: %zu\n"
                  "state digest: %s\n",
                  path.c_str(), d.program.c_str(), static_cast<unsigned long long>(d.step), d.solvent.size(),
                  d.colloids.size(), digestHex(stateDigest(d.step, d.solvent, d.colloids)).c_str());
      return 0;
    }
    if (*keys) {
      for (const std::string& line : config::describeKeys()) std::printf("%s\n", line.c_str());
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
        requireFrameRendering(config);
        simPtr = std::make_unique<Simulation>(config, std::move(data));
      } else {
        config = resolveConfig(runOpts);
        requireFrameRendering(config);
        if (outputDir.empty()) outputDir = defaultOutputDir(runOpts.configFiles);
        if (!overwrite && std::filesystem::exists(std::filesystem::path(outputDir) / "config.toml"))
          throw IoError("output folder '" + outputDir +
                        "' already holds a run; choose another --output or pass --overwrite");
        simPtr = std::make_unique<Simulation>(config);  // colloid insertion can still fail: before anything is written
        prepareOutputDirectory(outputDir);
        // A replaced run must not leave checkpoints or VTK files that a later --restart or ParaView would pick up.
        for (const char* old :
             {"checkpoints", "fields", "fields.pvd", "colloids", "colloids.pvd", "deposits", "deposits.pvd",
              "units.toml", "frames_flow", "frames_microscope"})
          std::filesystem::remove_all(std::filesystem::path(outputDir) / old);
        writeRunUnits(config, outputDir);
      }
      Simulation& sim = *simPtr;
      if (config.output.vtkInterval > 0) {
        sim.addHook(std::make_unique<VtkFieldWriter>(config));
        if (config.colloids.enabled()) {
          sim.addHook(std::make_unique<VtkColloidWriter>(config));
          sim.addHook(std::make_unique<VtkDepositWriter>(config));
        }
      }
#ifdef CLOGSIM_HAVE_RENDER
      if (config.output.frameInterval > 0) sim.addHook(std::make_unique<render::FrameWriter>(config));
#endif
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
        if (config.box.walls() && bodyForce(config) != 0.0 && s.steady)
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
