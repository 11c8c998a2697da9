#include "sim/Progress.h"

#include <unistd.h>

#include <cstdio>

namespace clogsim {

Progress::Progress(bool enabled, std::int64_t total, std::string label, double periodSeconds)
    : enabled_(enabled), terminal_(::isatty(STDERR_FILENO) != 0), total_(total), label_(std::move(label)),
      period_(terminal_ ? 0.5 : periodSeconds), start_(Clock::now()), last_(start_) {}

double Progress::elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

void Progress::update(std::int64_t done) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (std::chrono::duration<double>(now - last_).count() < period_ && done < total_) return;
  last_ = now;
  const double t = elapsed();
  const double rate = t > 0 ? static_cast<double>(done) / t : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
  const double pct = total_ > 0 ? 100.0 * static_cast<double>(done) / static_cast<double>(total_) : 100.0;
  std::fprintf(stderr, "%s[clogsim] %s %lld/%lld (%.0f%%)  %.0f %ss/s  ETA %.0f s%s", terminal_ ? "\r" : "",
               label_.c_str(), static_cast<long long>(done), static_cast<long long>(total_), pct, rate,
               label_.c_str(), eta, terminal_ ? "   " : "\n");
  std::fflush(stderr);
  printed_ = true;
}

void Progress::finish() {
  if (enabled_ && printed_ && terminal_) std::fputc('\n', stderr);
}

}  // namespace clogsim
