#pragma once
// SIGINT / SIGTERM ask clogsim to stop: the handler only sets a flag (nothing
// else is async-signal-safe). The run loop checks it after every step, writes
// a checkpoint and the open output, and returns; every other long loop
// (set-up, insertion, rendering, encoding) calls checkStop(), which throws
// Interrupted, so that the command ends with exit code 128 + N and removes
// what it had half written.
#include <string>

namespace clogsim {

class StopSignal {
 public:
  /// Installs the handlers for SIGINT and SIGTERM (idempotent).
  static void install();
  /// The signal number received, or 0.
  static int received();
  /// Forgets a received signal (tests).
  static void clear();
  /// Throws Interrupted (naming `during`) if a signal was received.
  static void checkStop(const char* during);
  /// "SIGINT", "SIGTERM" or "signal N".
  static std::string name(int signal);
};

}  // namespace clogsim
