#include "core/StopSignal.h"

#include <csignal>

#include "core/Errors.h"

namespace clogsim {
namespace {
volatile std::sig_atomic_t g_signal = 0;
extern "C" void onStopSignal(int sig) { g_signal = sig; }
}  // namespace

void StopSignal::install() {
  struct sigaction sa {};
  sa.sa_handler = onStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // a write interrupted by the signal carries on
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

int StopSignal::received() { return g_signal; }
void StopSignal::clear() { g_signal = 0; }

std::string StopSignal::name(int signal) {
  if (signal == SIGINT) return "SIGINT";
  if (signal == SIGTERM) return "SIGTERM";
  return "signal " + std::to_string(signal);
}

void StopSignal::checkStop(const char* during) {
  if (const int sig = g_signal) throw Interrupted(sig, "stopped by " + name(sig) + " during " + during);
}

}  // namespace clogsim
