#include "sim/StopSignal.h"

#include <csignal>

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

}  // namespace clogsim
