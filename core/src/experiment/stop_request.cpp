#include "morphodev/experiment/stop_request.hpp"

#include <atomic>
#include <csignal>

namespace morphodev {

namespace {

// Lock-free atomics are safe in a signal handler and between threads.
std::atomic<int> g_requested{0};
std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "signal-safe flag");

extern "C" void on_stop_signal(int signal) {
  if (g_requested != 0) {
    // Second signal: the default action ends the process now.
    std::signal(signal, SIG_DFL);
    std::raise(signal);
    return;
  }
  g_signal = signal;
  g_requested = 1;
}

}  // namespace

void install_stop_handlers() {
  struct sigaction action = {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

void request_stop(int signal) {
  g_signal = signal;
  g_requested = 1;
}

bool stop_requested() { return g_requested != 0; }

int stop_signal() { return g_signal; }

void clear_stop_request() {
  g_requested = 0;
  g_signal = 0;
}

}  // namespace morphodev
