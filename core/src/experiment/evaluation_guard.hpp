#pragma once

/// @file
/// Evaluations that misbehave: a plugin that throws, returns a non-finite fitness, or never
/// returns (internal).

#include <chrono>
#include <condition_variable>
#include <list>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "morphodev/experiment/evaluator.hpp"

namespace morphodev::detail {

/// Ends the process (exit code kWatchdogExitCode) when an evaluation runs longer than a limit
/// in wall-clock seconds. A hung plugin cannot be stopped from outside its thread; every file
/// is written atomically, so ending the process keeps the last checkpoint whole.
class Watchdog {
 public:
  /// The exit code after a hung evaluation.
  static constexpr int kWatchdogExitCode = 3;

  /// A watchdog with a limit in seconds; 0 or less: none.
  explicit Watchdog(double limit_seconds);
  /// Stops the watchdog thread.
  ~Watchdog();
  Watchdog(const Watchdog&) = delete;
  Watchdog& operator=(const Watchdog&) = delete;

  /// Watches one evaluation for its lifetime.
  class Scope {
   public:
    /// Starts watching; `what` names the evaluation in the message.
    Scope(Watchdog& watchdog, std::string what);
    /// Stops watching.
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    Watchdog& watchdog_;
    bool active_ = false;
    std::list<std::pair<std::chrono::steady_clock::time_point, std::string>>::iterator entry_;
  };

 private:
  void watch();

  double limit_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::list<std::pair<std::chrono::steady_clock::time_point, std::string>> running_;
  std::thread thread_;
};

/// Reports each distinct evaluation failure once on stderr. Thread-safe.
class FailureLog {
 public:
  /// Logs the message unless it was logged before.
  void report(const std::string& message);

 private:
  std::mutex mutex_;
  std::set<std::string> seen_;
};

}  // namespace morphodev::detail
