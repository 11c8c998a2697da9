// clogsim run: one simulation into a run folder, or its continuation from a
// checkpoint (--restart). Everything is checked before anything is written.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <optional>
#include <thread>

#include "app/CliConfig.h"
#include "app/Command.h"
#include "app/ExitCodes.h"
#include "catalyst/CatalystRun.h"
#include "core/Files.h"
#include "core/SystemMemory.h"
#include "core/Threads.h"
#include "core/Errors.h"
#include "core/Format.h"
#include "io/Checkpoint.h"
#include "io/ConfigFile.h"
#include "io/ConfigKeys.h"
#include "io/PvdIndex.h"
#include "io/Restart.h"
#include "io/RunRecord.h"
#include "parallel/DistributedSlot.h"
#include "parallel/DistributedSolvent.h"
#include "parallel/MpiWorld.h"
#include "sim/MemoryEstimate.h"
#include "sim/Simulation.h"
#include "sim/SlotRun.h"
#include "study/PhysicalUnits.h"
#include "vtkio/VtkColloidWriter.h"
#include "vtkio/VtkDepositWriter.h"
#include "vtkio/VtkFieldWriter.h"
#include "vtkio/VtkSeries.h"
#include "vtkio/VtkSlotWriter.h"
#include "vtkio/VtkSphereWriter.h"
#ifdef CLOGSIM_HAVE_RENDER  // CLOGSIM_RENDER=OFF builds the simulator alone
#include "FrameWriter.h"
#endif

namespace clogsim {
namespace {
namespace fs = std::filesystem;

struct RunOptions {
  CommonOptions common;
  std::string output, restart;
  std::vector<std::string> catalystScripts;  ///< --catalyst, in the order given
  bool overwrite = false, progress = false, quiet = false;
  bool check = false;  ///< --check: validate only, write nothing
};

std::string defaultOutputDir(const std::vector<std::string>& configFiles) {
  const std::string stem = configFiles.empty() ? "default" : fs::path(configFiles.front()).stem().string();
  return (fs::path("out") / stem).string();
}

// Frames during the run are drawn by the render library.
void requireFrameRendering(const Config& c) {
#ifndef CLOGSIM_HAVE_RENDER
  if (c.output.frameInterval > 0)
    throw ConfigError("output.frame_interval needs a build with rendering (CLOGSIM_RENDER=ON); set it to 0");
#else
  (void)c;
#endif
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
  m.writeFile((fs::path(dir) / "units.toml").string());
}

// Every check of a new run that needs no allocation: the config (memory
// estimate included), the build, the scripts, the output folder.
Config checkedNewRun(const RunOptions& o, std::string& dir) {
  const Config config = resolveConfig(o.common);
  requireFrameRendering(config);
  catalyst::checkScripts(o.catalystScripts);
  if (dir.empty()) dir = defaultOutputDir(o.common.configFiles);
  if (!o.overwrite && fs::exists(fs::path(dir) / "config.toml"))
    throw IoError("output folder '" + dir + "' already holds a run; choose another --output or pass --overwrite");
  return config;
}

void checkMpiRun(Config& config);

// clogsim run --check: the checks of a run (or of a restart), then what it would hold; nothing is written.
// Under mpirun also the checks of the decomposition, printed once (rank 0).
int checkOnly(const RunOptions& o) {
  std::string dir = o.output;
  Config config;
  if (o.restart.empty()) {
    config = checkedNewRun(o, dir);
  } else {
    const Restart r = openRestart(o.restart, [&](Config& c) { applyOptions(c, o.common); });
    requireFrameRendering(r.config);
    catalyst::checkScripts(o.catalystScripts);
    config = r.config;
    dir = r.runDir;
  }
  if (mpi::active()) checkMpiRun(config);
  const MemoryEstimate m = estimateMemory(config);
  const std::uint64_t available = availableMemoryBytes();
  std::printf("config ok: %zu solvent particles, %zu discs, about %s of memory (%s available); would write %s\n",
              solventParticleCount(config), colloidCount(config), formatBytes(m.total()).c_str(),
              available ? formatBytes(static_cast<double>(available)).c_str() : "unknown", dir.c_str());
  return exit_code::kOk;
}

// Prepares the folder of a new run. A replaced run must not leave
// checkpoints or VTK files that a later --restart or ParaView would pick up.
void prepareNewRunFolder(const std::string& dir) {
  prepareOutputDirectory(dir);
  for (const char* old : {"checkpoints", "fields", "fields.pvd", "colloids", "colloids.pvd", "deposits",
                          "deposits.pvd", "units.toml", "frames_flow", "frames_microscope", "coverage.csv",
                          "profile.csv", "summary.txt", "catalyst", "catalyst.log"})
    fs::remove_all(fs::path(dir) / old);
}

// A new run of a checked config (checkedNewRun): a fresh folder.
std::unique_ptr<Simulation> newRun(const Config& config, const std::string& dir) {
  auto sim = std::make_unique<Simulation>(config);  // colloid insertion can still fail: before anything is written
  prepareNewRunFolder(dir);
  writeRunUnits(config, dir);
  return sim;
}

// A new MPI run's rank 0: the discs only; every rank builds its slab of the
// solvent (DistributedSolvent::FreshStart).
std::unique_ptr<Simulation> newMpiRun(const Config& config, const std::string& dir) {
  State start;
  start.config = config;
  start.colloids = initialColloids(config);  // can still fail: before anything is written
  auto sim = std::make_unique<Simulation>(config, std::move(start), Simulation::NewRunFrom{});
  prepareNewRunFolder(dir);
  writeRunUnits(config, dir);
  return sim;
}

// The folder a restart continues in: the run's own; --output may only name it.
std::string restartFolder(const std::string& output, const Restart& r) {
  if (!output.empty() && fs::weakly_canonical(output) != fs::weakly_canonical(r.runDir))
    throw ConfigError("--restart continues in the run's own folder '" + r.runDir + "'; drop --output");
  return r.runDir;
}

// Progress on stderr: as run.progress says, or forced by --progress, never with --quiet.
bool showProgress(const RunOptions& o, const Config& config) {
  const ProgressMode mode = config.run.progress;
  return !o.quiet && (mode == ProgressMode::Always || o.progress ||
                      (mode == ProgressMode::Auto && ::isatty(STDERR_FILENO)));
}

// A continuation: the checkpoint's state and config, the command line's changes.
std::unique_ptr<Simulation> continuedRun(const RunOptions& o, std::string& dir, Restart r) {
  dir = restartFolder(dir, r);
  requireFrameRendering(r.config);
  catalyst::checkScripts(o.catalystScripts);
  configureThreads(r.config.run.threads);
  auto sim = std::make_unique<Simulation>(r.config, std::move(r.state), std::move(r.accumulators));
  tidyRunFolder(r);
  return sim;
}

void addOutputs(Simulation& sim, const std::string& dir, const std::vector<std::string>& catalystScripts) {
  const Config& config = sim.state().config;
  sim.addHook(std::make_unique<RunRecord>());
  sim.setCheckpointer(std::make_unique<HdfCheckpointer>(dir));
  if (config.output.vtkInterval > 0) {
    sim.addHook(std::make_unique<VtkFieldWriter>(config, mpi::size() > 1));  // in pieces over MPI ranks
    if (config.colloids.enabled()) {
      sim.addHook(std::make_unique<VtkColloidWriter>(config));
      sim.addHook(std::make_unique<VtkDepositWriter>(config));
    }
  }
#ifdef CLOGSIM_HAVE_RENDER
  if (config.output.frameInterval > 0) sim.addHook(std::make_unique<render::FrameWriter>(config));
#endif
  if (!catalystScripts.empty()) sim.addHook(catalyst::makeHook(config, catalystScripts));
}

void printResult(const Simulation& sim, const RunSummary& s, const std::string& dir) {
  const Config& config = sim.state().config;
  std::printf("%s: %lld steps of %zu particles in %.1f s (%.1f M particle-steps/s)\n", dir.c_str(),
              static_cast<long long>(s.steps), solventParticleCount(config), s.seconds, s.particleStepsPerSecond / 1e6);
  if (!s.settled.empty()) std::printf("stopped early at step %llu: settled (%s)\n",
                                      static_cast<unsigned long long>(sim.state().step), s.settled.c_str());
  const ProfileResult& p = s.profile;
  if (p.steady)
    std::printf("viscosity from the Poiseuille fit: %.4f +- %.4f (analytic %.4f, %+.2f %%), wall slip %.4f / %.4f "
                "+- %.4f\n",
                p.fit.viscosity, p.viscosityError, p.analyticViscosity,
                100.0 * (p.fit.viscosity / p.analyticViscosity - 1.0), p.fit.slipLow, p.fit.slipHigh, p.slipError);
  const bool colloids = config.colloids.enabled(), vtk = config.output.vtkInterval > 0;
  std::printf("output: %s/{config.toml,timeseries.csv,profile.csv,summary.txt%s,checkpoints/%s%s}\n", dir.c_str(),
              colloids && config.box.walls() ? ",coverage.csv" : "", vtk ? ",fields.pvd,fields/" : "",
              vtk && colloids ? ",colloids.pvd,colloids/,deposits.pvd,deposits/" : "");
}

// Rank 0's wall time per phase of an MPI run's step.
void printPhases(const std::vector<std::pair<std::string, double>>& phases, double steps) {
  std::printf("MPI: rank 0's time per phase, ms per step:");
  for (const auto& [name, seconds] : phases) std::printf(" %s %.3f;", name.c_str(), 1e3 * seconds / steps);
  std::printf("\n");
}

// A 3-D restart's state as the slot's run loop takes it (moved out of `r`).
SlotResume slotResumeOf(Restart& r) {
  SlotResume resume;
  resume.step = r.state.step;
  SolventParticles& s = r.state.solvent;
  resume.particles.x = std::move(s.x);
  resume.particles.y = std::move(s.y);
  resume.particles.vx = std::move(s.vx);
  resume.particles.vy = std::move(s.vy);
  resume.particles.z = std::move(r.z);
  resume.particles.vz = std::move(r.vz);
  if (r.state.colloids.size() > 0) resume.spheres = spheresOf(r.state.colloids, r.colloidZ, r.colloidVz, r.colloidFz);
  resume.accumulators = std::move(r.accumulators);
  return resume;
}

// The slot's run on every MPI rank (parallel/DistributedSlot.h): rank 0's
// `resume` (a continued run) is scattered, then let go. Rank 0 prints the
// ranks' exchanges and memory.
SlotRunResult runSlotOnRanks(const RunOptions& o, const Config& config, const std::string& dir,
                             const SlotFieldOutput& out, SlotResume& resume, double g) {
  const bool writer = mpi::rank() == 0, continued = !o.restart.empty();
  std::vector<std::uint64_t> step{resume.step};
  mpi::broadcastArray(step);  // the others know the step rank 0 read
  std::unique_ptr<DistributedSlot> share =
      continued ? std::make_unique<DistributedSlot>(config, g, writer ? &resume.particles : nullptr,
                                                    writer ? &resume.spheres : nullptr, step[0])
                : std::make_unique<DistributedSlot>(config, g);
  resume.particles = {};  // scattered: rank 0 lets the whole solvent go
  const SlotRunResult r = runSlotLoop(config, dir, out, showProgress(o, config) && writer, *share,
                                      writer && continued ? &resume : nullptr, continued);
  const auto [memory0, memoryOthers] = mpi::peakMemory();
  if (o.quiet || !writer || r.steps == 0) return r;
  const double steps = static_cast<double>(r.steps);
  const std::string layers = share->layout().z > 1
                                 ? " and " + std::to_string(share->layerSlabs().thinnest()) + "-" +
                                       std::to_string(share->layerSlabs().rowsOf(0)) + " layers along z"
                                 : "";
  std::printf("MPI: %d ranks (%d along y x %d along z), slabs of %d-%d rows along y%s; rank 0 per step: %.1f "
              "messages, %.0f bytes, %.1f particles migrated",
              mpi::size(), share->layout().y, share->layout().z, share->slabs().thinnest(), share->slabs().rowsOf(0),
              layers.c_str(),
              static_cast<double>(share->messagesSent()) / steps, static_cast<double>(share->bytesSent()) / steps,
              static_cast<double>(share->migrated()) / steps);
  if (share->forceSums().calls > 0)
    std::printf(", %.1f sphere-force reductions of %.0f bytes in all", static_cast<double>(share->forceSums().calls) / steps,
                static_cast<double>(share->forceSums().bytes) / steps);
  std::printf("; peak memory rank 0 %.0f MB, the others at most %.0f MB\n", static_cast<double>(memory0) / 1e6,
              static_cast<double>(memoryOthers) / 1e6);
  printPhases(share->phaseSeconds(), steps);
  return r;
}

void printSlotResult(const SlotRunResult& r, const Config& config, const std::string& dir) {
  const bool ranks = mpi::active(), spheres = config.colloids.enabled(), vtk = config.output.vtkInterval > 0;
  std::printf("%s: %lld steps of the 3-D slot in %.1f s%s\n", dir.c_str(), static_cast<long long>(r.steps), r.seconds,
              ranks ? (" on " + std::to_string(mpi::size()) + " MPI ranks").c_str() : "");
  std::printf("mean velocity %.5g a0/t0 (%lld rows of the second half), clean slot (series solution) %.5g "
              "(%+.2f %%)\n", r.meanVelocity, static_cast<long long>(r.averagedRows), r.cleanMeanVelocity,
              r.cleanMeanVelocity != 0.0 ? 100.0 * (r.meanVelocity / r.cleanMeanVelocity - 1.0) : 0.0);
  if (spheres)
    std::printf("spheres: %zu, %d on a wall and %d deposited at the end, %s\n", r.spheres, r.deposits.onWall,
                r.deposits.deposited, r.deposits.blocked ? "blocked" : "not blocked");
  std::printf("output: %s/{config.toml,timeseries.csv,summary.txt,checkpoints/%s%s}\n", dir.c_str(),
              vtk ? ",fields.pvd,fields/" : "", vtk && spheres ? ",spheres.pvd,spheres/" : "");
}

// A 3-D slot (box.lz > 0): its run (sim/SlotRun.h) with the 3-D field
// series, the spheres' series when colloids are on, and checkpoints, new or
// continued; frames and Catalyst are not built for it yet, and are refused
// before anything is written. Under mpirun every rank comes here: the
// solvent is decomposed (parallel/DistributedSlot.h), rank 0 alone
// prepares the folder and writes the files (`restart` is rank 0's).
// `config`: checked by checkedNewRun, or the restart's.
// What a 3-D run refuses before anything is written (under mpirun: on every rank, said once).
void requireSlotSupport(const RunOptions& o, const Config& config) {
  if (!o.catalystScripts.empty()) throw ConfigError("--catalyst does not take a 3-D slot (box.lz > 0) yet");
  if (config.output.frameInterval > 0)
    throw ConfigError("output.frame_interval: frames of a 3-D slot (box.lz > 0) are not built yet; set it to 0");
  slotBodyForce(config);
}

int slotRun(const RunOptions& o, const std::string& dir, const Config& config, Restart* restart) {
  requireSlotSupport(o, config);
  const double g = slotBodyForce(config);
  const bool ranks = mpi::active(), writer = mpi::rank() == 0;
  PvdIndex index((fs::path(dir) / "fields.pvd").string());
  const bool spheres = config.colloids.enabled();
  PvdIndex sphereIndex((fs::path(dir) / "spheres.pvd").string());
  SlotResume resume;
  if (restart) {
    resume = slotResumeOf(*restart);
    index.rebuildUpTo(resume.step, config.solvent.dt, "fields", "vti");
    if (spheres) sphereIndex.rebuildUpTo(resume.step, config.solvent.dt, "spheres", "vtu");
    tidyRunFolder(*restart);
  } else if (writer) {
    prepareNewRunFolder(dir);
    writeFileAtomic((fs::path(dir) / "config.toml").string(), provenanceComment() + "\n" + toToml(config));
  }
  if (writer) {
    fs::create_directories(fs::path(dir) / "fields");
    if (spheres) fs::create_directories(fs::path(dir) / "spheres");
    fs::create_directories(Checkpoint::folder(dir));
  }
  // Two or more ranks write the fields in pieces, named by a .pvti (vtkio/VtkSlotWriter.h).
  const std::string fieldExt = mpi::size() > 1 ? "pvti" : "vti";
  auto relative = [&](std::uint64_t step) { return "fields/" + PvdIndex::fileName("fields", step, fieldExt); };
  SlotFieldOutput out;
  out.path = [&](std::uint64_t step) { return (fs::path(dir) / relative(step)).string(); };
  out.write = [&](const SlotFields& f, std::uint64_t step, const std::string& path) {
    writeSlotFieldFile(f, config, step, path);
  };
  out.listed = [&](std::uint64_t step) {
    index.add(step, static_cast<double>(step) * config.solvent.dt, relative(step));
  };
  out.piece = [&](const SlotFields& f, std::uint64_t step, int rank) {
    writeSlotFieldFile(f, config, step, (fs::path(dir) / "fields" / vtkseries::pieceName("fields", step, rank)).string());
  };
  out.pieces = [&](std::uint64_t step, const std::vector<SlotFieldRegion>& pieces) {
    writeFileAtomic(out.path(step), slotPvti(config, pieces, step));
    out.listed(step);
  };
  out.spheres = [&](const Spheres& s, const SphereDepositSummary& d, std::uint64_t step) {
    const std::string name = "spheres/" + PvdIndex::fileName("spheres", step, "vtu");
    writeSphereFile(s, d, config, step, (fs::path(dir) / name).string());
    sphereIndex.add(step, static_cast<double>(step) * config.solvent.dt, name);
  };
  out.checkpoint = [&](std::uint64_t step, const SolventParticles3& p, const Spheres& s, const NamedArrays& acc) {
    const std::string path = Checkpoint::pathFor(dir, step);
    Checkpoint::writeSlot(path, config, step, p, s, acc);
    Checkpoint::prune(dir);
    return path;
  };
  out.collectiveCheckpoint = [&](std::uint64_t step, const SolventIdBlock& block, const Spheres& s,
                                  const NamedArrays& acc) {
    State meta;
    meta.config = config;
    meta.step = step;
    return Checkpoint::writeCollectiveIn(dir, meta, block, acc, &s);
  };
  const SlotRunResult r = ranks ? runSlotOnRanks(o, config, dir, out, resume, g)
                                : runSlot(config, dir, out, showProgress(o, config), restart ? &resume : nullptr);
  if (r.stoppedBySignal) {
    if (writer)
      std::fprintf(stderr, "clogsim: stopped by signal %d; checkpoint %s; continue with: %sclogsim run --restart %s\n",
                   r.stoppedBySignal, r.lastCheckpoint.c_str(), ranks ? "mpirun ... " : "", dir.c_str());
    return exit_code::signalled(r.stoppedBySignal);
  }
  if (!o.quiet && writer) printSlotResult(r, config, dir);
  return exit_code::kOk;
}

// ---- an MPI run (mpirun -np N clogsim run ...) -----------------------------------

// What an MPI run takes in this version: the 2-D capillary, with or
// without walls and colloids, driven or not. The rest is refused before
// anything is written.

// Threads per rank: run.threads, or else the machine's cores shared by the ranks on it.
int threadsPerRank(const Config& c) {
  if (c.run.threads > 0) return c.run.threads;
  if (std::getenv("OMP_NUM_THREADS")) return 0;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, mpi::localSize()));
}

void printExchanges(const DistributedSolvent& d, int threads) {
  const ExchangeCounts x = d.exchanges();
  const double steps = static_cast<double>(std::max<std::uint64_t>(x.steps, 1));
  const std::string grid = d.gridInterval() > 0 ? "; the whole grid's sums to rank 0 every " +
                                                      std::to_string(d.gridInterval()) + " steps (frames, Catalyst)"
                                                : "";
  const mpi::CountedSum& sums = x.colloidSums;
  const std::string reductions =
      sums.calls > 0 ? ", " + printfNumber("%.1f", static_cast<double>(sums.calls) / steps) +
                           " colloid-force reductions of " + printfNumber("%.0f", static_cast<double>(sums.bytes) / steps) +
                           " bytes in all (" + printfNumber("%.3f", 1e3 * sums.seconds / steps) + " ms)"
                     : "";
  std::printf("MPI: %d ranks x %d threads, slabs of %d-%d rows along y; rank 0 per step: %.1f messages, %.0f bytes, "
              "%.1f particles migrated%s, %.3f ms exchanging; outputs' sums %.1f s%s\n",
              d.slabs().ranks(), threads, d.slabs().thinnest(), d.slabs().rowsOf(0), static_cast<double>(x.messages) / steps,
              static_cast<double>(x.bytes) / steps, static_cast<double>(x.migrated) / steps, reductions.c_str(),
              1e3 * x.seconds / steps, x.gatherSeconds, grid.c_str());
  printPhases(d.phaseSeconds(), steps);
}

// The exit code main() gives an error (ExitCodes.h).
int exitCodeOf(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const ConfigError&) {
    return exit_code::kBadInput;
  } catch (const IoError&) {
    return exit_code::kFileError;
  } catch (...) {
    return exit_code::kFailure;
  }
}

// How an MPI run starts. No rank goes on (and writes) before all passed
// its checks; a failure is reported by the lowest rank that met it, and
// every rank exits with its code. A new run's config is read and checked on
// every rank, and every rank builds its own slab of the initial state (rank
// 0 the discs too, for its outputs). A restart's checkpoint is read by rank 0 alone, which sends
// the others its config and run folder here, and their particles and the
// colloids when the decomposition is set up (DistributedSolvent): no other
// rank reads the checkpoint or holds the whole state.
struct MpiRunStart {
  std::string dir;
  std::optional<Restart> restart;
  Config config;
};

void readMpiRun(const RunOptions& o, MpiRunStart& start) {
  start.dir = o.output;
  if (o.restart.empty()) {
    start.config = checkedNewRun(o, start.dir);
    return;
  }
  if (mpi::rank() != 0) return;
  Restart& r = start.restart.emplace(openRestart(o.restart, [&](Config& c) { applyOptions(c, o.common); }));
  start.dir = restartFolder(start.dir, r);
  start.config = r.config;
  if (r.state.step >= static_cast<std::uint64_t>(start.config.run.steps))
    throw ConfigError("the checkpoint is at step " + std::to_string(r.state.step) + " and run.steps = " +
                      std::to_string(start.config.run.steps) + ": nothing to continue; raise it with --set run.steps=N");
}

void checkMpiRun(Config& config) {
  config.solvent.exactSums = true;  // sums independent of the decomposition
  if (config.box.threeD())
    DistributedSlot::checkDecomposition(config, mpi::size());
  else
    DistributedSolvent::checkDecomposition(config, mpi::size());
}

// Runs `check` on every rank. If it failed on any, the lowest such rank
// rethrows its error (printed once) and the others get its exit code.
std::optional<int> onEveryRank(const std::function<void()>& check) {
  std::exception_ptr failure;
  try {
    check();
  } catch (...) {
    failure = std::current_exception();
  }
  if (const int first = mpi::firstFailingRank(failure != nullptr); first >= 0) {
    const int code = mpi::broadcast(failure ? exitCodeOf(failure) : 0, first);
    if (mpi::rank() != first) return code;
    mpi::setReporter(true);
    std::rethrow_exception(failure);
  }
  return std::nullopt;
}

// The loop of the ranks other than 0: the run loop's schedule of steps,
// outputs and checkpoints (Simulation::run), which rank 0 follows with every
// output. These ranks write their pieces of the VTK fields (the one output
// written by every rank) and their share of each checkpoint.
int followRun(const Config& config, const std::string& dir, bool catalyst, bool restarted) {
  std::unique_ptr<DistributedSolvent> made =
      restarted ? std::make_unique<DistributedSolvent>(config, nullptr, catalyst)
                : std::make_unique<DistributedSolvent>(config, DistributedSolvent::FreshStart{}, catalyst);
  DistributedSolvent& share = *made;
  State local;
  local.config = config;
  local.step = share.startStep();
  if (!restarted) share.startOutputs(local);  // rank 0's first time-series row
  CollectiveCheckpointer checkpoints(dir, share);  // the ranks write checkpoints together
  std::unique_ptr<VtkFieldWriter> fields;
  if (config.output.vtkInterval > 0) {
    fields = std::make_unique<VtkFieldWriter>(config, true);
    if (restarted) fields->restore({});  // its rows of rank 0's checkpoint sums
    fields->begin(local, dir, restarted);
  }
  auto checkpoint = [&] {
    NamedArrays none;
    if (fields) fields->save(none);  // to rank 0, which writes the sums
    checkpoints.write(local, none);
  };
  int signal = 0;
  while (local.step < static_cast<std::uint64_t>(config.run.steps)) {
    share.step(local);
    if (fields) fields->afterStep(local);
    if (Simulation::periodicCheckpointDue(config, local.step)) checkpoint();
    const Stepper::StopVote vote = share.voteStop(false);  // rank 0's outputs decide whether it settled
    if (vote.signal) signal = vote.signal;
    if (vote.signal || vote.settled) break;
  }
  checkpoint();
  if (signal) return exit_code::signalled(signal);
  mpi::peakMemory();
  return exit_code::kOk;
}

int mpiRun(const RunOptions& o) {
  MpiRunStart start;
  if (const auto code = onEveryRank([&] { readMpiRun(o, start); })) return *code;
  if (!o.restart.empty()) {  // the others take the config and folder rank 0 read
    std::string toml = mpi::rank() == 0 ? toToml(start.config) : "";
    mpi::broadcastBytes(toml);
    mpi::broadcastBytes(start.dir);
    if (mpi::rank() != 0) loadConfigText(start.config, toml, "the checkpoint's config (from rank 0)");
  }
  if (const auto code = onEveryRank([&] {
        checkMpiRun(start.config);
        if (start.config.box.threeD()) requireSlotSupport(o, start.config);
      }))
    return *code;
  std::string& dir = start.dir;
  std::optional<Restart>& restart = start.restart;
  const Config& config = start.config;
  // Not written into the config: the run's files stay the same on any layout.
  const int threads = configureThreads(threadsPerRank(config), false);
  // From here an error on one rank ends them all (main.cpp).
  mpi::setRunning(true);
  if (config.box.threeD()) return slotRun(o, dir, config, restart ? &*restart : nullptr);
  if (mpi::rank() != 0) return followRun(config, dir, !o.catalystScripts.empty(), !o.restart.empty());
  std::unique_ptr<Simulation> sim;
  if (restart) {
    restart->config = config;
    sim = continuedRun(o, dir, std::move(*restart));
    configureThreads(threads, false);  // continuedRun set the config's
  } else {
    sim = newMpiRun(config, dir);
  }
  const bool catalyst = !o.catalystScripts.empty();
  auto share = restart ? std::make_unique<DistributedSolvent>(config, &sim->state(), catalyst)
                       : std::make_unique<DistributedSolvent>(config, DistributedSolvent::FreshStart{}, catalyst);
  if (!restart) share->startOutputs(sim->state());
  const DistributedSolvent& view = *share;
  sim->setStepper(std::move(share));
  addOutputs(*sim, dir, o.catalystScripts);
  sim->setCheckpointer(std::make_unique<CollectiveCheckpointer>(dir, view));  // in place of addOutputs' one
  const RunSummary s = sim->run(dir, showProgress(o, config));
  if (s.stoppedBySignal) {
    std::fprintf(stderr, "clogsim: stopped by signal %d at step %llu; checkpoint %s; continue with: mpirun ... "
                 "clogsim run --restart %s\n", s.stoppedBySignal,
                 static_cast<unsigned long long>(sim->state().step), s.lastCheckpoint.c_str(), dir.c_str());
    return exit_code::signalled(s.stoppedBySignal);
  }
  const auto [memory0, memoryOthers] = mpi::peakMemory();
  if (!o.quiet) {
    printResult(*sim, s, dir);
    printExchanges(view, threads);
    const char* why = restart ? " (it read the whole checkpoint, let go after the start)" : "";
    std::printf("MPI: peak memory: rank 0 %.0f MB%s", static_cast<double>(memory0) / 1e6, why);
    if (mpi::size() > 1) std::printf(", the other ranks at most %.0f MB", static_cast<double>(memoryOthers) / 1e6);
    std::printf("\n");
  }
  return exit_code::kOk;
}

class RunCommand : public Command {
 public:
  explicit RunCommand(CLI::App& app) {
    cmd_ = app.add_subcommand("run", "run a simulation into an output folder");
    addConfigOptions(cmd_, o_.common);
    cmd_->add_option("-o,--output", o_.output, "output folder (default: out/<config name>)");
    cmd_->add_flag("--overwrite", o_.overwrite, "replace the files of an earlier run in the output folder");
    cmd_->add_flag("--progress", o_.progress, "print progress even when stderr is not a terminal");
    cmd_->add_flag("-q,--quiet", o_.quiet, "no progress and no summary");
    cmd_->add_flag("--check", o_.check,
                   "only check the config (or the restart) and the memory it needs, print what the run would hold, "
                   "write nothing; exit 0 when it would start, 2 on bad input");
    cmd_->add_option("--restart", o_.restart,
                     "continue the run in this folder from its newest checkpoint (or from this checkpoint file); "
                     "--set may change " + config::restartKeysText());
    cmd_->add_option("--catalyst", o_.catalystScripts,
                     "run this ParaView Catalyst script in situ every output.catalyst_interval steps (repeatable; "
                     "pipelines/catalyst/)")
        ->type_name("SCRIPT.py")
        ->allow_extra_args(false);
  }
  bool chosen() const override { return cmd_->parsed(); }
  int run() override {
    if (o_.check) return mpi::rank() == 0 ? checkOnly(o_) : exit_code::kOk;  // under mpirun: said once
    if (mpi::active()) return mpiRun(o_);
    std::string dir = o_.output;
    std::unique_ptr<Simulation> sim;
    if (o_.restart.empty()) {
      const Config config = checkedNewRun(o_, dir);
      if (config.box.threeD()) return slotRun(o_, dir, config, nullptr);
      sim = newRun(config, dir);
    } else {
      Restart r = openRestart(o_.restart, [&](Config& c) { applyOptions(c, o_.common); });
      if (r.config.box.threeD()) {
        dir = restartFolder(dir, r);
        configureThreads(r.config.run.threads);
        return slotRun(o_, dir, r.config, &r);
      }
      sim = continuedRun(o_, dir, std::move(r));
    }
    addOutputs(*sim, dir, o_.catalystScripts);
    const RunSummary s = sim->run(dir, showProgress(o_, sim->state().config));
    if (s.stoppedBySignal) {
      std::fprintf(stderr,
                   "clogsim: stopped by signal %d at step %llu; checkpoint %s; continue with: clogsim run --restart "
                   "%s\n",
                   s.stoppedBySignal, static_cast<unsigned long long>(sim->state().step), s.lastCheckpoint.c_str(),
                   dir.c_str());
      return exit_code::signalled(s.stoppedBySignal);
    }
    if (!o_.quiet) printResult(*sim, s, dir);
    return exit_code::kOk;
  }

 private:
  CLI::App* cmd_;
  RunOptions o_;
};

}  // namespace

std::unique_ptr<Command> makeRunCommand(CLI::App& app) { return std::make_unique<RunCommand>(app); }

}  // namespace clogsim
