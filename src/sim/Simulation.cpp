#include "sim/Simulation.h"

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "colloids/DepositAnalysis.h"
#include "core/Units.h"
#include "core/Files.h"
#include "io/ConfigFile.h"
#include "sim/CleanReference.h"
#include "sim/Progress.h"
#include "sim/SettleDetector.h"
#include "sim/StopSignal.h"
#include "solvent/SrdTheory.h"

namespace clogsim {
namespace fs = std::filesystem;

namespace {

double analyticNu(const SolventParams& s) {
  return srd_theory::kinematicViscosity(s.density, s.kT, s.mass, s.dt, units::degToRad(s.alphaDeg));
}

// Appends rows to a CSV file and flushes each, so a killed run keeps its rows.
class CsvAppender {
 public:
  CsvAppender(const std::string& path, const std::string& header) : path_(path) {
    f_ = std::fopen(path.c_str(), "wb");
    if (!f_) throw IoError("cannot write '" + path + "': " + std::strerror(errno));
    write(header);
  }
  /// Continues an existing file after a restart at `step`: rows of later
  /// steps (written before a kill, after the checkpoint) are dropped first.
  CsvAppender(const std::string& path, std::uint64_t step) : path_(path) {
    std::FILE* in = std::fopen(path.c_str(), "rb");
    if (!in) throw IoError("restart: cannot read '" + path + "': " + std::strerror(errno));
    std::string kept, line;
    for (int ch; (ch = std::fgetc(in)) != EOF;) {
      line += static_cast<char>(ch);
      if (ch != '\n') continue;
      const bool data = !line.empty() && line[0] >= '0' && line[0] <= '9';
      if (!data || std::strtoull(line.c_str(), nullptr, 10) <= step) kept += line;
      line.clear();
    }
    std::fclose(in);
    writeFileAtomic(path, kept);
    f_ = std::fopen(path.c_str(), "ab");
    if (!f_) throw IoError("cannot write '" + path + "': " + std::strerror(errno));
  }
  ~CsvAppender() {
    if (f_) std::fclose(f_);
  }
  CsvAppender(const CsvAppender&) = delete;
  CsvAppender& operator=(const CsvAppender&) = delete;
  void write(const std::string& text) {
    if (std::fputs(text.c_str(), f_) < 0 || std::fflush(f_) != 0)
      throw IoError("cannot write '" + path_ + "': " + std::strerror(errno));
  }

 private:
  std::string path_;
  std::FILE* f_ = nullptr;
};

std::string k0Comment(const CleanFlow& k0) {
  std::ostringstream os;
  os.precision(6);
  os << "# k0 = " << k0.k0 << " a0/t0 (" << k0.source;
  if (k0.error > 0.0) os << ", statistical error " << k0.error << " a0/t0 from " << k0.steps << " steps";
  os << "; see sim/CleanReference.h)\n";
  return os.str();
}

std::string row(std::initializer_list<double> values) {
  std::ostringstream os;
  os.precision(10);
  bool first = true;
  for (double v : values) {
    os << (first ? "" : ",") << v;
    first = false;
  }
  os << "\n";
  return os.str();
}

}  // namespace

double poiseuilleVelocity(double x, double lx, double g, double nu) { return g * x * (lx - x) / (2.0 * nu); }

Simulation::Simulation(const Config& config) : state_(makeInitialState(config)), integrator_(config) {}

Simulation::Simulation(const Config& config, CheckpointData restored) : integrator_(config) {
  if (restored.solvent.size() != solventParticleCount(config))
    throw IoError("checkpoint holds " + std::to_string(restored.solvent.size()) + " solvent particles, its config " +
                  std::to_string(solventParticleCount(config)));
  const std::size_t colloids = config.colloids.enabled() ? colloidCount(config) : 0;
  if (restored.colloids.size() != colloids)
    throw IoError("checkpoint holds " + std::to_string(restored.colloids.size()) + " colloids, its config " +
                  std::to_string(colloids));
  state_.config = config;
  state_.solvent = std::move(restored.solvent);
  state_.colloids = std::move(restored.colloids);
  state_.step = restored.step;
  restoredAccumulators_ = std::move(restored.accumulators);
  restarted_ = true;
}

void Simulation::addHook(std::unique_ptr<OutputHook> hook) { hooks_.push_back(std::move(hook)); }

void Simulation::advance(std::int64_t steps) {
  for (std::int64_t i = 0; i < steps; ++i) integrator_.step(state_);
}

RunSummary Simulation::run(const std::string& outputDir, bool progressOn) {
  using Clock = std::chrono::steady_clock;
  const Config& c = state_.config;
  const fs::path dir(outputDir);
  const std::uint64_t startStep = state_.step;
  const auto total = static_cast<std::uint64_t>(c.run.steps);
  if (restarted_ && startStep >= total)
    throw ConfigError("the checkpoint is at step " + std::to_string(startStep) + " and run.steps = " +
                      std::to_string(total) + ": nothing to continue; raise it with --set run.steps=N");
  const int bins = c.output.profileBins > 0 ? c.output.profileBins : c.box.lx;
  // Eight blocks of samples for the error bars of the fit.
  const std::int64_t sampled = (c.run.steps - std::min(c.run.steps, c.run.warmup)) / c.output.sampleInterval;
  VelocityProfile profile(c.box, bins, std::max<std::int64_t>(1, sampled / 8));

  // Detachments: discs that were deposited at one row and free at the next, counted over the run.
  double detachments = 0.0;
  std::vector<std::uint8_t> lastState;  // deposit state per colloid id at the previous row
  double tempSum = 0.0, kSum = 0.0;
  int tempRows = 0, kRows = 0;
  // ---- restart: partial sums of the averages, and the hooks (issue 6) ----
  if (restarted_) {
    try {
      profile.restore(restoredAccumulators_, "profile.");
      const auto it = restoredAccumulators_.find("summary.temperature");
      if (it == restoredAccumulators_.end() || it->second.size() != 2)
        throw std::runtime_error("checkpoint lacks 'summary.temperature'");
      tempSum = it->second[0];
      tempRows = static_cast<int>(it->second[1]);
      if (const auto k = restoredAccumulators_.find("summary.detachments");
          k != restoredAccumulators_.end() && k->second.size() == 1)
        detachments = k->second[0];
      if (const auto k = restoredAccumulators_.find("summary.k_over_k0");
          k != restoredAccumulators_.end() && k->second.size() == 2) {
        kSum = k->second[0];
        kRows = static_cast<int>(k->second[1]);
      }
    } catch (const std::runtime_error& e) {
      throw IoError(std::string("restart: ") + e.what());
    }
  }
  // ---- k0 of k/k0 and the physical time (issue 4) ----
  CleanFlow k0;
  if (restarted_ && restoredAccumulators_.count("flow.k0") && restoredAccumulators_.at("flow.k0").size() == 2) {
    k0.k0 = restoredAccumulators_.at("flow.k0")[0];
    k0.error = restoredAccumulators_.at("flow.k0")[1];
    k0.source = c.flow.k0 == K0Source::Reference ? "reference (measured before the restart)" : k0.source;
    if (c.flow.k0 == K0Source::Given) k0.source = "given";
  } else {
    k0 = cleanChannelFlow(c, progressOn);
  }
  // Early stop of a settled deposition run, fed with every row on the output grid.
  std::unique_ptr<SettleDetector> settle;
  if (c.run.stopWhenSettled) {
    settle = std::make_unique<SettleDetector>((c.run.settleWindow + c.output.interval - 1) / c.output.interval,
                                              c.run.settleTolerance);
    if (restarted_) {
      try {
        settle->restore(restoredAccumulators_, "settle.");
      } catch (const std::runtime_error& e) {
        throw IoError(std::string("restart: ") + e.what());
      }
    }
  }
  const double hoursPerTime = c.output.secondsPerTime / 3600.0;
  for (auto& h : hooks_) {
    h->begin(state_, outputDir, restarted_);
    if (restarted_) h->restore(restoredAccumulators_);
  }
  auto accumulators = [&] {
    NamedArrays a;
    profile.save(a, "profile.");
    a["summary.temperature"] = {tempSum, static_cast<double>(tempRows)};
    a["flow.k0"] = {k0.k0, k0.error};
    a["summary.k_over_k0"] = {kSum, static_cast<double>(kRows)};
    a["summary.detachments"] = {detachments};
    if (settle) settle->save(a, "settle.");
    for (const auto& h : hooks_) h->save(a);
    return a;
  };
  // Written only now: a restart that fails above leaves the folder as it was.
  const std::string seriesPath = (dir / "timeseries.csv").string();
  std::unique_ptr<CsvAppender> seriesFile =
      restarted_ ? std::make_unique<CsvAppender>(seriesPath, startStep)
                 : std::make_unique<CsvAppender>(
                       seriesPath,
                       provenanceComment() +
                           "# units: a0 (cell size), t0 = a0 sqrt(m/kT), m (solvent particle mass), kT\n"
                           "# step: collision steps; time: t0; time_h: physical hours (output.seconds_per_time; "
                           "nan if not calibrated); mean_vx, mean_vy: a0/t0; flux: a0^2/t0 (<v_y> Lx); "
                           "k_over_k0: mean_vy / k0; temperature: kT; px, py: m a0/t0; kinetic_energy: kT\n"
                           "# deposited, free, largest_cluster: colloids; blocked: 1 if a deposit spans the gap; "
                           "detachments: deposited discs found free at the next row, summed over the run; "
                           "open_width: a0, the widest gap between deposits across the narrowest cross-section "
                           "(colloids/DepositAnalysis.h; box.lx when nothing is deposited, nan without walls)\n" +
                           k0Comment(k0) +
                           "step,time,time_h,mean_vx,mean_vy,flux,k_over_k0,temperature,px,py,kinetic_energy,"
                           "deposited,free,largest_cluster,blocked,detachments,open_width\n");
  CsvAppender& series = *seriesFile;
  // Deposit bookkeeping: a row per output interval, and the wall coverage per segment.
  std::unique_ptr<DepositAnalysis> deposits;
  std::unique_ptr<CsvAppender> coverage;
  if (c.colloids.enabled()) {
    deposits = std::make_unique<DepositAnalysis>(c.box, c.colloids);
    const std::string coveragePath = (dir / "coverage.csv").string();
    if (c.box.walls())
      coverage = restarted_ ? std::make_unique<CsvAppender>(coveragePath, startStep)
                            : std::make_unique<CsvAppender>(
                                  coveragePath,
                                  provenanceComment() + "# fraction of each of " +
                                      std::to_string(c.colloids.coverageSegments) +
                                      " segments along y covered by discs on the wall (wall 0: x = 0, wall 1: x "
                                      "= Lx)\nstep,wall,coverage...\n");
  }
  writeFileAtomic((dir / "config.toml").string(), provenanceComment() + "\n" + toToml(c));
  // The deposit states of the colloids, by id; counts deposited -> free since the last call.
  auto trackDetachments = [&](const DepositSummary& d) {
    const Colloids& col = state_.colloids;
    const bool first = lastState.empty();
    if (first) lastState.assign(col.size(), 0);
    for (std::size_t i = 0; i < col.size() && i < d.state.size(); ++i) {
      const auto now = static_cast<std::uint8_t>(d.state[i]);
      std::uint8_t& before = lastState.at(col.id[i]);
      if (!first && before != 0 && now == 0) detachments += 1.0;
      before = now;
    }
  };
  if (deposits && restarted_) trackDetachments(deposits->analyse(state_.colloids));
  auto writeRow = [&](const FlowMoments& f) -> DepositSummary {
    DepositSummary d;
    if (deposits) {
      d = deposits->analyse(state_.colloids);
      trackDetachments(d);
    }
    const double hours = hoursPerTime > 0.0 ? state_.time() * hoursPerTime : std::nan("");
    std::string line = row({static_cast<double>(state_.step), state_.time(), hours, f.meanVx, f.meanVy, f.flux,
                            k0.k0 != 0.0 ? f.meanVy / k0.k0 : std::nan(""), f.temperature, f.px, f.py, f.kinetic, static_cast<double>(d.deposited),
                            static_cast<double>(d.free), static_cast<double>(d.largestCluster),
                            d.blocked ? 1.0 : 0.0, detachments,
                            deposits ? d.openWidth : (c.box.walls() ? c.box.lx : std::nan(""))});
    series.write(line);
    if (coverage)
      for (int w = 0; w < 2; ++w) {
        std::ostringstream os;
        os << state_.step << "," << w;
        for (double v : w == 0 ? d.coverageLow : d.coverageHigh) os << "," << v;
        coverage->write(os.str() + "\n");
      }
    return d;
  };
  RunSummary sum;
  std::vector<double> hookSeconds(hooks_.size(), 0.0);  // wall time of each hook, s
  fs::create_directories(Checkpoint::folder(outputDir));
  auto checkpoint = [&] {
    const auto t0 = Clock::now();
    sum.lastCheckpoint = Checkpoint::pathFor(outputDir, state_.step);
    Checkpoint::write(sum.lastCheckpoint, state_, accumulators());
    Checkpoint::prune(outputDir);
    sum.checkpointSeconds += std::chrono::duration<double>(Clock::now() - t0).count();
  };
  StopSignal::install();

  Progress progress(progressOn, static_cast<std::int64_t>(total - startStep), "step");
  auto outputStart = Clock::now();
  auto outputDone = [&] { sum.outputSeconds += std::chrono::duration<double>(Clock::now() - outputStart).count(); };
  if (!restarted_) writeRow(measureFlow(state_));
  while (state_.step < total) {
    integrator_.step(state_);
    outputStart = Clock::now();
    const auto step = static_cast<std::int64_t>(state_.step);
    if (step > c.run.warmup && step % c.output.sampleInterval == 0) profile.sample(state_);
    if (step % c.output.interval == 0 || state_.step == total) {
      const FlowMoments f = measureFlow(state_);
      const DepositSummary d = writeRow(f);
      if (settle && step % c.output.interval == 0)
        sum.settled = settle->add(k0.k0 != 0.0 ? f.meanVy / k0.k0 : std::nan(""), d.free, d.blocked);
      if (step > c.run.warmup) {
        tempSum += f.temperature;
        ++tempRows;
        if (k0.k0 != 0.0) {
          kSum += f.meanVy / k0.k0;
          ++kRows;
        }
      }
    }
    for (std::size_t k = 0; k < hooks_.size(); ++k) {
      const auto hookStart = Clock::now();
      hooks_[k]->afterStep(state_);
      const double dt = std::chrono::duration<double>(Clock::now() - hookStart).count();
      hookSeconds[k] += dt;
      sum.hookSeconds += dt;
    }
    const std::int64_t every = c.output.checkpointInterval;
    if (every > 0 && step % every == 0 && state_.step != total) checkpoint();
    outputDone();
    progress.update(static_cast<std::int64_t>(state_.step - startStep));
    if (const int sig = StopSignal::received()) {
      sum.stoppedBySignal = sig;
      break;
    }
    if (!sum.settled.empty()) break;
  }
  // The last checkpoint: a finished run can be extended (--restart with a larger run.steps).
  outputStart = Clock::now();
  checkpoint();
  outputDone();
  progress.finish();
  const auto stepsDone = static_cast<std::int64_t>(state_.step - startStep);

  sum.steps = stepsDone;
  sum.seconds = progress.elapsed();
  sum.particleStepsPerSecond =
      sum.seconds > 0 ? static_cast<double>(stepsDone) * static_cast<double>(state_.solvent.size()) / sum.seconds : 0;
  if (sum.stoppedBySignal) return sum;  // profile and summary are written by the run that finishes
  sum.analyticViscosity = analyticNu(c.solvent);
  sum.meanTemperature = tempRows > 0 ? tempSum / tempRows : 0.0;
  const double g = bodyForce(c);

  if (profile.samples() > 0) {
    sum.fit = profile.fit(g);
    const std::vector<ParabolaFit> blocks = profile.blockFits(g);
    if (blocks.size() >= 2) {
      auto stderrOf = [&](auto get) {
        double m = 0, m2 = 0;
        for (const ParabolaFit& b : blocks) {
          m += get(b);
          m2 += get(b) * get(b);
        }
        const double nb = static_cast<double>(blocks.size());
        m /= nb;
        return std::sqrt(std::max(0.0, m2 / nb - m * m) / (nb - 1.0));
      };
      sum.viscosityError = stderrOf([](const ParabolaFit& f) { return f.viscosity; });
      sum.slipError = stderrOf([](const ParabolaFit& f) { return 0.5 * (f.slipLow + f.slipHigh); });
    }
    std::ostringstream os;
    os << provenanceComment()
       << "# velocity profile across the channel, averaged over " << profile.samples()
       << " samples after step " << c.run.warmup << "\n"
       << "# x: a0 (strip centre); vy, vx, *_fit, *_analytic: a0/t0; density: particles per a0^2\n"
       << "# vy_analytic: g x (Lx - x) / (2 nu) with the analytic SRD viscosity nu = " << sum.analyticViscosity
       << "\nx,vy,vx,density,vy_fit,vy_analytic\n";
    for (int b = 0; b < bins; ++b) {
      const double x = profile.binCentre(b);
      const double analytic = c.box.walls() ? poiseuilleVelocity(x, c.box.lx, g, sum.analyticViscosity) : 0.0;
      os << row({x, profile.vy(b), profile.vx(b), profile.density(b, c.box.ly), sum.fit.at(x), analytic});
    }
    writeFileAtomic((dir / "profile.csv").string(), os.str());
  }

  std::ostringstream os;
  os.precision(6);
  os << versionString() << "\n"
     << "steps: " << sum.steps << "  wall time: " << sum.seconds << " s  ("
     << sum.particleStepsPerSecond / 1e6 << " M particle-steps/s)\n"
     << "solvent particles: " << state_.solvent.size() << "\n"
     << "output: " << sum.outputSeconds << " s (" << 100.0 * sum.outputSeconds / std::max(sum.seconds, 1e-9)
     << " % of the wall time; VTK series " << sum.hookSeconds << " s, checkpoints " << sum.checkpointSeconds
     << " s)\n";
  for (std::size_t k = 0; k < hooks_.size(); ++k)
    os << "  series " << hooks_[k]->name() << ": " << hooks_[k]->bytesWritten() << " bytes written in this run, "
       << hookSeconds[k] << " s\n";
  if (!sum.settled.empty())
    os << "stopped at step " << state_.step << " of " << total << ": settled (" << sum.settled << ")\n";
  os << driving(c).text() << k0Comment(k0).substr(2);
  if (kRows > 0) os << "mean k/k0 after warm-up: " << kSum / kRows << " over " << kRows << " rows\n";
  os << "mean temperature after warm-up: " << sum.meanTemperature << " kT (target " << c.solvent.kT << ")\n"
     << "analytic kinematic viscosity: " << sum.analyticViscosity << " a0^2/t0\n";
  if (const ColloidDynamics* md = integrator_.colloidDynamics())
    os << "colloid MD (this run): " << c.colloids.mdSteps << " MD steps per collision, " << md->meanNear()
       << " near solvent per collision, " << md->substeppedParticles() << " sub-cycled particle-steps ("
       << md->substeps() << " substeps, largest k " << md->maxSubstepsUsed() << "), skin margin violations "
       << md->marginViolations() << "\n";
  if (profile.samples() > 0 && c.box.walls() && g != 0.0 && c.colloids.enabled())
    os << "(no viscosity fit: with colloids the profile is not the clean-slit parabola; see profile.csv)\n";
  if (profile.samples() > 0 && c.box.walls() && g != 0.0 && !c.colloids.enabled()) {
    const double tau = c.box.lx * c.box.lx / (units::pi * units::pi * sum.analyticViscosity);
    os << "fitted kinematic viscosity:   " << sum.fit.viscosity << " +- " << sum.viscosityError << " a0^2/t0 ("
       << 100.0 * (sum.fit.viscosity / sum.analyticViscosity - 1.0) << " % from analytic)\n"
       << "  (error: spread of 8 time blocks; the slowest flow mode lives tau = W^2/(pi^2 nu) = " << tau
       << " t0, and the average spans " << static_cast<double>(c.run.steps - c.run.warmup) * c.solvent.dt / tau
       << " tau)\n";
    sum.steady = static_cast<double>(c.run.warmup) * c.solvent.dt >= 3.0 * tau;
    if (!sum.steady)
      os << "  WARNING: run.warmup is under 3 tau: the flow was still developing and the fit does not\n"
            "  measure the viscosity; set run.warmup to at least "
         << static_cast<std::int64_t>(std::ceil(4.0 * tau / c.solvent.dt)) << " steps.\n";
    os
       << "centre-line velocity: " << sum.fit.centreVelocity << " a0/t0 (analytic "
       << poiseuilleVelocity(0.5 * c.box.lx, c.box.lx, g, sum.analyticViscosity) << ")\n"
       << "wall slip (fit at x=0, x=Lx over centre): " << sum.fit.slipLow << ", " << sum.fit.slipHigh << " +- "
       << sum.slipError << "\n";
  }
  writeFileAtomic((dir / "summary.txt").string(), os.str());
  return sum;
}

}  // namespace clogsim
