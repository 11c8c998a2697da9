#pragma once
// When has a deposition run said what it has to say? Fed one time-series row
// at a time (every output.interval steps), it reports the run as settled when
// over the last `window` rows either
//   * every disc is deposited (no free disc in any of those rows) and k/k0 is
//     steady: the mean k/k0 of those rows differs from the mean of the window
//     before by at most `tolerance` (absolute, in units of k0); or
//   * the capillary is blocked (a deposit spans the gap) in every one of
//     them: a blockage held for the whole window.
// The run then stops early (run.stop_when_settled); without either it runs to
// run.steps. The rows it holds go into checkpoints, so a restarted run stops
// at the same step as a straight one.
#include <cstdint>
#include <deque>
#include <string>

#include "sim/OutputHook.h"

namespace clogsim {

class SettleDetector {
 public:
  /// `window`: rows per window (>= 1); `tolerance`: largest change of the
  /// window mean of k/k0 that counts as steady.
  SettleDetector(std::int64_t window, double tolerance) : window_(window), tolerance_(tolerance) {}

  /// Adds one row; returns why the run has settled, or "" while it has not.
  std::string add(double kOverK0, int freeDiscs, bool blocked);

  void save(NamedArrays& out, const std::string& prefix) const;
  void restore(const NamedArrays& in, const std::string& prefix);

 private:
  struct Row {
    double k;
    int free;
    bool blocked;
  };
  std::int64_t window_;
  double tolerance_;
  std::deque<Row> rows_;  // the last 2 windows
};

}  // namespace clogsim
