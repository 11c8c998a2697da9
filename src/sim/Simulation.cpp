#include "sim/Simulation.h"

#include <chrono>
#include <filesystem>
#include <sstream>

#include "core/Files.h"
#include "sim/Progress.h"
#include "core/StopSignal.h"

namespace clogsim {
namespace fs = std::filesystem;

namespace {
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }
}  // namespace

Simulation::Simulation(const Config& config) : Simulation(config, makeInitialState(config), NewRunFrom{}) {}

Simulation::Simulation(const Config& config, State initial, NewRunFrom)
    : state_(std::move(initial)), integrator_(std::make_unique<Integrator>(config)) {}

Simulation::Simulation(const Config& config, State restored, NamedArrays accumulators)
    : state_(std::move(restored)), integrator_(std::make_unique<Integrator>(config)), restarted_(true),
      restoredAccumulators_(std::move(accumulators)) {
  if (state_.solvent.size() != solventParticleCount(config))
    throw IoError("checkpoint holds " + std::to_string(state_.solvent.size()) + " solvent particles, its config " +
                  std::to_string(solventParticleCount(config)));
  if (state_.colloids.size() != colloidCount(config))
    throw IoError("checkpoint holds " + std::to_string(state_.colloids.size()) + " colloids, its config " +
                  std::to_string(colloidCount(config)));
  state_.config = config;
}

void Simulation::setStepper(std::unique_ptr<Stepper> stepper) {
  stepper_ = std::move(stepper);
  integrator_.reset();
}

void Simulation::addHook(std::unique_ptr<OutputHook> hook) { hooks_.push_back(std::move(hook)); }

void Simulation::setCheckpointer(std::unique_ptr<Checkpointer> checkpointer) {
  checkpointer_ = std::move(checkpointer);
}

void Simulation::advance(std::int64_t steps) {
  for (std::int64_t i = 0; i < steps; ++i) {
    StopSignal::checkStop("the simulation (nothing of it is kept)");
    stepper().step(state_);
  }
}

RunSummary Simulation::run(const std::string& outputDir, bool progressOn) {
  const Config& c = state_.config;
  const std::uint64_t startStep = state_.step, total = static_cast<std::uint64_t>(c.run.steps);
  if (restarted_ && startStep >= total)
    throw ConfigError("the checkpoint is at step " + std::to_string(startStep) + " and run.steps = " +
                      std::to_string(total) + ": nothing to continue; raise it with --set run.steps=N");
  beginOutputs(outputDir, progressOn);
  StopSignal::install();
  RunSummary sum;
  std::vector<double> hookSeconds(hooks_.size(), 0.0);
  Progress progress(progressOn, static_cast<std::int64_t>(total - startStep), "step");
  while (state_.step < total) {
    stepper().step(state_);
    afterStep(sum, hookSeconds);
    progress.update(static_cast<std::int64_t>(state_.step - startStep));
    std::string settled;
    for (const auto& h : hooks_)
      if (settled.empty()) settled = h->stopReason();
    const Stepper::StopVote vote = stepper().voteStop(!settled.empty());
    if ((sum.stoppedBySignal = vote.signal)) break;
    if (vote.settled) {
      sum.settled = settled;
      break;
    }
  }
  checkpoint(sum);  // the last one: a finished run can be extended (--restart, larger run.steps)
  progress.finish();
  sum.steps = static_cast<std::int64_t>(state_.step - startStep);
  sum.seconds = progress.elapsed();
  sum.particleStepsPerSecond = sum.seconds > 0 ? static_cast<double>(sum.steps) *
                                                     static_cast<double>(solventParticleCount(c)) / sum.seconds
                                               : 0.0;
  if (sum.stoppedBySignal) return sum;  // profile and summary are written by the run that finishes
  for (const auto& h : hooks_) h->finish(state_);
  sum.profile = profile_->result();
  sum.meanTemperature = series_->meanTemperature();
  writeSummary(outputDir, sum, hookSeconds);
  return sum;
}

void Simulation::beginOutputs(const std::string& dir, bool progress) {
  // The run's own outputs come first: the time series also measures k0.
  const Config& c = state_.config;
  auto series = std::make_unique<TimeSeriesHook>(c, progress);
  auto profile = std::make_unique<ProfileHook>(c);
  series_ = series.get();
  profile_ = profile.get();
  hooks_.insert(hooks_.begin(), std::move(profile));
  hooks_.insert(hooks_.begin(), std::move(series));
  // A continuation takes up the partial sums first: a checkpoint that lacks
  // or mis-sizes one is refused before any output file is touched.
  if (restarted_)
    for (auto& h : hooks_) {
      try {
        h->restore(restoredAccumulators_);
      } catch (const IoError&) {
        throw;
      } catch (const std::runtime_error& e) {
        throw IoError(std::string("restart: ") + e.what());
      }
    }
  for (auto& h : hooks_) h->begin(state_, dir, restarted_);
}

void Simulation::afterStep(RunSummary& sum, std::vector<double>& hookSeconds) {
  for (std::size_t k = 0; k < hooks_.size(); ++k) {
    const auto t0 = Clock::now();
    hooks_[k]->afterStep(state_);
    const double dt = secondsSince(t0);
    hookSeconds[k] += dt;
    sum.hookSeconds += dt;
    sum.outputSeconds += dt;
  }
  if (periodicCheckpointDue(state_.config, state_.step)) checkpoint(sum);
}

bool Simulation::periodicCheckpointDue(const Config& config, std::uint64_t step) {
  const std::int64_t every = config.output.checkpointInterval;
  const auto s = static_cast<std::int64_t>(step);
  return every > 0 && s % every == 0 && s != config.run.steps;
}

void Simulation::checkpoint(RunSummary& sum) {
  if (!checkpointer_) return;
  const auto t0 = Clock::now();
  sum.lastCheckpoint = checkpointer_->write(state_, accumulators());
  const double dt = secondsSince(t0);
  sum.checkpointSeconds += dt;
  sum.outputSeconds += dt;
}

NamedArrays Simulation::accumulators() const {
  NamedArrays a;
  for (const auto& h : hooks_) h->save(a);
  return a;
}

void Simulation::writeSummary(const std::string& dir, const RunSummary& sum,
                              const std::vector<double>& hookSeconds) const {
  const Config& c = state_.config;
  std::ostringstream os;
  os.precision(6);
  os << versionString() << "\n"
     << "steps: " << sum.steps << "  wall time: " << sum.seconds << " s  (" << sum.particleStepsPerSecond / 1e6
     << " M particle-steps/s)\n"
     << "solvent particles: " << solventParticleCount(c) << "\n"
     << "output: " << sum.outputSeconds << " s (" << 100.0 * sum.outputSeconds / std::max(sum.seconds, 1e-9)
     << " % of the wall time; series " << sum.hookSeconds << " s, checkpoints " << sum.checkpointSeconds << " s)\n";
  for (std::size_t k = 0; k < hooks_.size(); ++k) {
    os << "  series " << hooks_[k]->name() << ": ";
    if (hooks_[k]->bytesWritten() > 0) os << hooks_[k]->bytesWritten() << " bytes written in this run, ";
    os << hookSeconds[k] << " s (" << 100.0 * hookSeconds[k] / std::max(sum.seconds, 1e-9)
       << " % of the wall time)\n";
  }
  os << "time per phase of the step (this run" << (stepper_ ? ", MPI rank 0" : "")
     << ", ms per step and share of the wall time):\n";
  const double perStep = 1e3 / static_cast<double>(std::max<std::int64_t>(sum.steps, 1));
  for (const auto& [name, seconds] : stepper().phaseSeconds())
    os << "  " << name << ": " << seconds * perStep << " ms (" << 100.0 * seconds / std::max(sum.seconds, 1e-9)
       << " %)\n";
  if (!sum.settled.empty())
    os << "stopped at step " << state_.step << " of " << c.run.steps << ": settled (" << sum.settled << ")\n";
  os << driving(c).text();
  if (const ColloidDynamics* md = stepper().colloidDynamics())
    os << "colloid MD (this run): " << c.colloids.mdSteps << " MD steps per collision, " << md->meanNear()
       << " near solvent per collision, " << md->substeppedParticles() << " sub-cycled particle-steps ("
       << md->substeps() << " substeps, largest k " << md->maxSubstepsUsed() << "), skin margin violations "
       << md->marginViolations() << "\n";
  for (const auto& h : hooks_) h->summarize(os);
  writeFileAtomic((fs::path(dir) / "summary.txt").string(), os.str());
}

}  // namespace clogsim
