#pragma once
// The time series of a run: timeseries.csv, one row every output.interval
// steps (and at the last step) with the time in t0 and in physical hours, the
// flow (mean velocity, flux, k/k0 against k0 of the clean channel:
// sim/CleanReference.h), temperature, momentum, kinetic energy and, with
// colloids, the deposits (deposited, free, largest cluster, blocked,
// detachments, the open width of the narrowest cross-section:
// deposits/DepositAnalysis.h); with colloids and walls also coverage.csv, the
// covered fraction of every wall segment at the same rows. It keeps the
// means after run.warmup for the summary, counts detachments (discs deposited
// at one row and free at the next) and, with run.stop_when_settled, asks the
// run to stop once it has settled (sim/SettleDetector.h).
#include <memory>
#include <vector>

#include "core/CsvAppender.h"
#include "deposits/DepositAnalysis.h"
#include "sim/CleanReference.h"
#include "sim/OutputHook.h"
#include "sim/SettleDetector.h"

namespace clogsim {

class TimeSeriesHook : public OutputHook {
 public:
  /// `progress`: a clean reference run for k0 reports its progress on stderr.
  TimeSeriesHook(const Config& config, bool progress);
  std::string name() const override { return "timeseries"; }
  void begin(const State& s, const std::string& dir, bool restarted) override;
  void afterStep(const State& s) override;
  void save(NamedArrays& out) const override;
  void restore(const NamedArrays& in) override;
  std::string stopReason() const override { return settled_; }
  void summarize(std::ostream& out) const override;

  const CleanFlow& k0() const { return k0_; }
  double meanTemperature() const { return tempRows_ > 0 ? tempSum_ / tempRows_ : 0.0; }

 private:
  /// `counted`: a row of the loop, which enters the means and the settling.
  void writeRow(const State& s, bool counted);
  /// Counts deposited -> free since the last row, by colloid id.
  void trackDetachments(const Colloids& c, const DepositSummary& d);
  std::string header() const;
  bool onGrid(std::uint64_t step) const;

  Config config_;
  bool progress_;
  CleanFlow k0_;
  std::unique_ptr<DepositAnalysis> deposits_;
  std::unique_ptr<SettleDetector> settle_;
  std::unique_ptr<CsvAppender> series_, coverage_;
  std::vector<std::uint8_t> lastState_;  // deposit state per colloid id at the previous row
  double detachments_ = 0.0, tempSum_ = 0.0, kSum_ = 0.0;
  int tempRows_ = 0, kRows_ = 0;
  std::string settled_;
};

}  // namespace clogsim
