#include "cases/protocols/stop_request.h"

#include <csignal>

namespace sb::cases {

namespace {

volatile std::sig_atomic_t g_signal = 0;
std::int64_t g_stop_step = -1;  // stop_at_step(); -1: none

// A second signal of either kind ends the process: both get their default
// action back (signal() is async-signal-safe, POSIX.1-2008 2.4.3).
extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

}  // namespace

void install_stop_handlers() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}
bool stop_requested(std::int64_t step) { return g_signal != 0 || (g_stop_step >= 0 && step >= g_stop_step); }
int stop_signal() { return g_signal != 0 ? static_cast<int>(g_signal) : SIGTERM; }
void stop_at_step(std::int64_t step) { g_stop_step = step; }
void clear_stop_request() {
  g_signal = 0;
  g_stop_step = -1;
}

}  // namespace sb::cases
