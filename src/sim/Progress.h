#pragma once
// Progress of a long loop on stderr: steps done, steps per second, ETA.
// On a terminal the line is redrawn in place; otherwise (when asked) one line
// is printed every `period` seconds.
#include <chrono>
#include <cstdint>
#include <string>

namespace clogsim {

class Progress {
 public:
  /// enabled: print at all; label: what is counted ("step", "run").
  Progress(bool enabled, std::int64_t total, std::string label, double periodSeconds = 10.0);
  void update(std::int64_t done);
  void finish();
  /// Seconds since construction.
  double elapsed() const;

 private:
  using Clock = std::chrono::steady_clock;
  bool enabled_, terminal_;
  std::int64_t total_;
  std::string label_;
  double period_;
  Clock::time_point start_, last_;
  bool printed_ = false;
};

}  // namespace clogsim
