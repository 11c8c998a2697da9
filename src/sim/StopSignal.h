#pragma once
// SIGINT / SIGTERM ask the run loop to stop: the handler only sets a flag
// (nothing else is async-signal-safe); the loop checks it after every step,
// writes a checkpoint and the open output, and returns.
namespace clogsim {

class StopSignal {
 public:
  /// Installs the handlers for SIGINT and SIGTERM (idempotent).
  static void install();
  /// The signal number received, or 0.
  static int received();
  /// Forgets a received signal (tests).
  static void clear();
};

}  // namespace clogsim
