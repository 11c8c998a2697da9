#include "sim/TimeSeriesHook.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "core/Files.h"
#include "sim/Observables.h"
#include "sim/OutputSchedule.h"
#include "core/Format.h"

namespace clogsim {
namespace fs = std::filesystem;

namespace {

std::string k0Comment(const CleanFlow& k0) {
  std::ostringstream os;
  os.precision(6);
  os << "# k0 = " << k0.k0 << " a0/t0 (" << k0.source;
  if (k0.error > 0.0) os << ", statistical error " << k0.error << " a0/t0 from " << k0.steps << " steps";
  os << "; see sim/CleanReference.h)\n";
  return os.str();
}

const std::vector<double>* find(const NamedArrays& in, const std::string& name, std::size_t size) {
  const auto it = in.find(name);
  return it != in.end() && it->second.size() == size ? &it->second : nullptr;
}

}  // namespace

TimeSeriesHook::TimeSeriesHook(const Config& config, bool progress) : config_(config), progress_(progress) {
  if (config.colloids.enabled())
    deposits_ = std::make_unique<DepositAnalysis>(Channel(config.box), config.colloids);
  if (config.run.stopWhenSettled)
    settle_ = std::make_unique<SettleDetector>(
        (config.run.settleWindow + config.output.interval - 1) / config.output.interval, config.run.settleTolerance);
}

bool TimeSeriesHook::onGrid(std::uint64_t step) const {
  return step % static_cast<std::uint64_t>(config_.output.interval) == 0;
}

std::string TimeSeriesHook::header() const {
  return provenanceComment() +
         "# units: a0 (cell size), t0 = a0 sqrt(m/kT), m (solvent particle mass), kT\n"
         "# step: collision steps; time: t0; time_h: physical hours (output.seconds_per_time; "
         "nan if not calibrated); mean_vx, mean_vy: a0/t0; flux: a0^2/t0 (<v_y> Lx); "
         "k_over_k0: mean_vy / k0; temperature: kT; px, py: m a0/t0; kinetic_energy: kT\n"
         "# deposited, free, largest_cluster: colloids; blocked: 1 if a deposit spans the gap; "
         "detachments: deposited discs found free at the next row, summed over the run; "
         "open_width: a0, the widest gap between deposits across the narrowest cross-section "
         "(deposits/DepositAnalysis.h; box.lx when nothing is deposited, nan without walls)\n" +
         k0Comment(k0_) +
         "step,time,time_h,mean_vx,mean_vy,flux,k_over_k0,temperature,px,py,kinetic_energy,"
         "deposited,free,largest_cluster,blocked,detachments,open_width\n";
}

void TimeSeriesHook::begin(const State& s, const std::string& dir, bool restarted) {
  const std::string seriesPath = (fs::path(dir) / "timeseries.csv").string();
  const std::string coveragePath = (fs::path(dir) / "coverage.csv").string();
  const bool coverage = deposits_ && config_.box.walls();
  if (restarted) {
    // Rows up to the checkpoint on the output grid (a finished run's last
    // row off the grid goes: the continuation writes the grid rows a straight run has).
    const std::uint64_t at = s.step;
    auto keep = [&](std::uint64_t step) { return step <= at && (onGrid(step) || step == 0); };
    series_ = std::make_unique<CsvAppender>(seriesPath, keep);
    if (coverage) coverage_ = std::make_unique<CsvAppender>(coveragePath, keep);
    if (deposits_) trackDetachments(s.colloids, deposits_->analyse(s.colloids));
    return;
  }
  k0_ = cleanChannelFlow(config_, progress_);
  series_ = std::make_unique<CsvAppender>(seriesPath, header());
  if (coverage)
    coverage_ = std::make_unique<CsvAppender>(
        coveragePath, provenanceComment() + "# fraction of each of " +
                          std::to_string(config_.colloids.coverageSegments) +
                          " segments along y covered by discs on the wall (wall 0: x = 0, wall 1: x = Lx)\n"
                          "step,wall,coverage...\n");
  writeRow(s, false);  // the start: no means, no settling yet
}

void TimeSeriesHook::afterStep(const State& s) {
  if (seriesRowDue(config_, s.step)) writeRow(s, true);
}

void TimeSeriesHook::trackDetachments(const Colloids& c, const DepositSummary& d) {
  const bool first = lastState_.empty();
  if (first) lastState_.assign(c.size(), 0);
  for (std::size_t i = 0; i < c.size() && i < d.state.size(); ++i) {
    const auto now = static_cast<std::uint8_t>(d.state[i]);
    std::uint8_t& before = lastState_.at(c.id[i]);
    if (!first && before != 0 && now == 0) detachments_ += 1.0;
    before = now;
  }
}

void TimeSeriesHook::writeRow(const State& s, bool counted) {
  const FlowMoments f = measureFlow(s);
  DepositSummary d;
  if (deposits_) {
    d = deposits_->analyse(s.colloids);
    trackDetachments(s.colloids, d);
  }
  const double hoursPerTime = config_.output.secondsPerTime / 3600.0;
  const double hours = hoursPerTime > 0.0 ? s.time() * hoursPerTime : std::nan("");
  const double k = k0_.k0 != 0.0 ? f.meanVy / k0_.k0 : std::nan("");
  const double open = deposits_ ? d.openWidth : (config_.box.walls() ? config_.box.lx : std::nan(""));
  series_->write(csvRow({static_cast<double>(s.step), s.time(), hours, f.meanVx, f.meanVy, f.flux, k, f.temperature,
                      f.px, f.py, f.kinetic, static_cast<double>(d.deposited), static_cast<double>(d.free),
                      static_cast<double>(d.largestCluster), d.blocked ? 1.0 : 0.0, detachments_, open}));
  if (coverage_)
    for (int w = 0; w < 2; ++w) {
      std::ostringstream os;
      os << s.step << "," << w;
      for (double v : w == 0 ? d.coverageLow : d.coverageHigh) os << "," << v;
      coverage_->write(os.str() + "\n");
    }
  if (!counted) return;
  if (settle_ && onGrid(s.step)) settled_ = settle_->add(k, d.free, d.blocked);
  if (static_cast<std::int64_t>(s.step) > config_.run.warmup) {
    tempSum_ += f.temperature;
    ++tempRows_;
    if (k0_.k0 != 0.0) {
      kSum_ += k;
      ++kRows_;
    }
  }
}

void TimeSeriesHook::save(NamedArrays& a) const {
  a["summary.temperature"] = {tempSum_, static_cast<double>(tempRows_)};
  a["flow.k0"] = {k0_.k0, k0_.error};
  a["summary.k_over_k0"] = {kSum_, static_cast<double>(kRows_)};
  a["summary.detachments"] = {detachments_};
  if (settle_) settle_->save(a, "settle.");
}

void TimeSeriesHook::restore(const NamedArrays& in) {
  const auto* temp = find(in, "summary.temperature", 2);
  if (!temp) throw IoError("restart: checkpoint lacks 'summary.temperature'");
  tempSum_ = (*temp)[0];
  tempRows_ = static_cast<int>((*temp)[1]);
  if (const auto* d = find(in, "summary.detachments", 1)) detachments_ = (*d)[0];
  if (const auto* k = find(in, "summary.k_over_k0", 2)) {
    kSum_ = (*k)[0];
    kRows_ = static_cast<int>((*k)[1]);
  }
  if (const auto* k0 = find(in, "flow.k0", 2)) {
    k0_.k0 = (*k0)[0];
    k0_.error = (*k0)[1];
    k0_.source = config_.flow.k0 == K0Source::Reference ? "reference (measured before the restart)"
                 : config_.flow.k0 == K0Source::Given  ? "given"
                                                       : "analytic";
  } else {
    k0_ = cleanChannelFlow(config_, progress_);
  }
  if (settle_) {
    try {
      settle_->restore(in, "settle.");
    } catch (const std::runtime_error& e) {
      throw IoError(std::string("restart: ") + e.what());
    }
  }
}

void TimeSeriesHook::summarize(std::ostream& os) const {
  os << k0Comment(k0_).substr(2);
  if (kRows_ > 0) os << "mean k/k0 after warm-up: " << kSum_ / kRows_ << " over " << kRows_ << " rows\n";
  os << "mean temperature after warm-up: " << meanTemperature() << " kT (target " << config_.solvent.kT << ")\n";
}

}  // namespace clogsim
