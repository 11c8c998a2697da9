#pragma once
// Where the wall time of a loop goes: a clock that splits elapsed time into
// numbered phases. start() sets the mark; lap(k) adds the time since the mark
// to phase k and moves the mark. One steady_clock read per lap (~20 ns), so
// it stays on in production runs (a collision step has ~100 laps and takes
// milliseconds).
#include <chrono>
#include <cstddef>
#include <vector>

namespace clogsim {

class PhaseClock {
 public:
  using Clock = std::chrono::steady_clock;

  explicit PhaseClock(std::size_t phases) : seconds_(phases, 0.0) {}

  void start() { mark_ = Clock::now(); }
  void lap(std::size_t phase) {
    const Clock::time_point t = Clock::now();
    seconds_[phase] += std::chrono::duration<double>(t - mark_).count();
    mark_ = t;
  }
  /// Adds seconds measured elsewhere to a phase.
  void add(std::size_t phase, double seconds) { seconds_[phase] += seconds; }
  double seconds(std::size_t phase) const { return seconds_[phase]; }
  std::size_t phases() const { return seconds_.size(); }
  void reset() { seconds_.assign(seconds_.size(), 0.0); }

 private:
  std::vector<double> seconds_;
  Clock::time_point mark_{};
};

}  // namespace clogsim
