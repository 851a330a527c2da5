#pragma once

/// @file
/// Process- and thread-level ODE set-up, and per-simulation random numbers for QuickStep.
///
/// ODE's QuickStep reorders constraint rows with dRand(), whose seed is one global variable of
/// libode: simulations stepping in parallel would disturb each other and results would depend
/// on thread timing. This library defines dRand() itself (an exported symbol that the dynamic
/// linker binds libode's calls to) and draws from the state of the simulation that is stepping
/// on the calling thread. If the override is not bound (for example when libode was loaded
/// globally before this library), steps are serialised and the global seed is saved/restored
/// around each one, which keeps results deterministic at the cost of parallel speed.

#include <cstdint>

namespace morphodev::ode {

/// dInitODE2 once per process and dAllocateODEDataForThread once per calling thread; dCloseODE
/// runs when the library unloads.
/// Cheap after the first call on a thread.
void prepare_thread();

/// Whether dRand() is per simulation (true) or global and serialised (false).
bool random_is_per_simulation();

/// Runs one ODE step with a simulation's own random state; construct around dWorldQuickStep.
class RandomScope {
 public:
  /// Makes `state` the random state of this thread until destruction.
  explicit RandomScope(std::uint32_t& state);
  /// Restores the previous state.
  ~RandomScope();
  RandomScope(const RandomScope&) = delete;
  RandomScope& operator=(const RandomScope&) = delete;

 private:
  std::uint32_t& state_;
  std::uint32_t* previous_;
  bool locked_;
};

}  // namespace morphodev::ode
