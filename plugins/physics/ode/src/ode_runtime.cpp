#include "ode_runtime.hpp"

#include <mutex>

#include <ode/ode.h>

namespace {

// Initial-exec TLS: QuickStep calls dRand() for every constraint row it reorders, and the
// default model of a dlopen'ed library reaches these through __tls_get_addr on every call (about
// 1 % of a study evaluation). glibc keeps spare static TLS for such small variables.
#define MORPHODEV_FAST_TLS __attribute__((tls_model("initial-exec")))

// The random state dRand() advances on this thread; null outside a RandomScope.
thread_local std::uint32_t* t_random_state MORPHODEV_FAST_TLS = nullptr;
thread_local std::uint32_t t_fallback_state MORPHODEV_FAST_TLS = 0;
thread_local bool t_allocated MORPHODEV_FAST_TLS = false;  // dAllocateODEDataForThread done

std::once_flag g_init_once;
bool g_per_simulation = false;  // written once under g_init_once, read-only afterwards
bool g_initialised = false;     // dInitODE2 done (under g_init_once)

// Gives ODE's process data, and the per-thread data of every thread, back when this library
// is unloaded (or the program ends): a plugin library outlives every simulation it made.
struct CloseAtUnload {
  ~CloseAtUnload() {
    if (g_initialised) dCloseODE();
  }
} g_close_at_unload;

std::mutex& serial_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

/// ODE's own generator (a 32-bit linear congruential one), on the calling thread's state.
extern "C" __attribute__((visibility("default"))) unsigned long dRand(void) {
  std::uint32_t& state = t_random_state != nullptr ? *t_random_state : t_fallback_state;
  state = 1664525u * state + 1013904223u;
  return state;
}

namespace morphodev::ode {

void prepare_thread() {
  std::call_once(g_init_once, [] {
    dInitODE2(0);
    g_initialised = true;
    dAllocateODEDataForThread(dAllocateMaskAll);
    // Does libode's dRandInt reach our dRand? Probe with a private state.
    std::uint32_t probe = 12345u;
    t_random_state = &probe;
    (void)dRandInt(1000);
    t_random_state = nullptr;
    g_per_simulation = probe != 12345u;
  });
  if (!t_allocated) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    t_allocated = true;
  }
}

bool random_is_per_simulation() {
  prepare_thread();
  return g_per_simulation;
}

RandomScope::RandomScope(std::uint32_t& state)
    : state_(state), previous_(t_random_state), locked_(!g_per_simulation) {
  if (locked_) {
    serial_mutex().lock();
    dRandSetSeed(state_);
  }
  t_random_state = &state_;
}

RandomScope::~RandomScope() {
  t_random_state = previous_;
  if (locked_) {
    state_ = static_cast<std::uint32_t>(dRandGetSeed());
    serial_mutex().unlock();
  }
}

}  // namespace morphodev::ode
