#include "evaluation_guard.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>

namespace morphodev::detail {

Watchdog::Watchdog(double limit_seconds) : limit_(limit_seconds) {
  if (limit_ > 0.0) thread_ = std::thread([this] { watch(); });
}

Watchdog::~Watchdog() {
  if (!thread_.joinable()) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

void Watchdog::watch() {
  const auto limit = std::chrono::duration<double>(limit_);
  const auto period = std::chrono::duration<double>(std::min(1.0, limit_ / 4.0));
  std::unique_lock<std::mutex> lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, period);
    const auto now = std::chrono::steady_clock::now();
    for (const auto& [start, what] : running_) {
      if (now - start > limit) {
        std::fprintf(stderr,
                     "\nmorphodev: %s has not returned after %g s (--evaluation-limit); a "
                     "plugin hangs. Stopping: every finished generation is saved, resume with "
                     "--resume once the plugin is fixed.\n",
                     what.c_str(), limit_);
        std::fflush(stderr);
        std::_Exit(kWatchdogExitCode);
      }
    }
  }
}

Watchdog::Scope::Scope(Watchdog& watchdog, std::string what) : watchdog_(watchdog) {
  if (!watchdog_.thread_.joinable()) return;
  std::lock_guard<std::mutex> lock(watchdog_.mutex_);
  entry_ = watchdog_.running_.emplace(watchdog_.running_.end(), std::chrono::steady_clock::now(),
                                      std::move(what));
  active_ = true;
}

Watchdog::Scope::~Scope() {
  if (!active_) return;
  std::lock_guard<std::mutex> lock(watchdog_.mutex_);
  watchdog_.running_.erase(entry_);
}

void FailureLog::report(const std::string& message) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!seen_.insert(message).second) return;
  std::fprintf(stderr,
               "morphodev: failed evaluation: %s (counted in failed_evaluations with the "
               "fitness floor; shown once)\n",
               message.c_str());
}

}  // namespace morphodev::detail

namespace morphodev {

void Evaluator::set_time_limit(double seconds) {
  watchdog_ = seconds > 0.0 ? std::make_shared<detail::Watchdog>(seconds) : nullptr;
}

EvaluationResult Evaluator::evaluate_guarded(const neat::Genome& genome,
                                             const RobotInstance& robot) const {
  static detail::FailureLog no_log;
  detail::FailureLog& log = failures_ ? *failures_ : no_log;
  std::optional<detail::Watchdog::Scope> scope;
  if (watchdog_) {
    scope.emplace(*watchdog_, "an evaluation of " + config_.name + " (" +
                                  config_.physics.plugin + ", " + config_.fitness.plugin + ")");
  }
  EvaluationResult result;
  try {
    result = evaluate(genome, robot);
  } catch (const std::exception& e) {
    result = EvaluationResult{};
    result.fitness = config_.evaluation.fitness_floor;
    result.sane = false;
    result.failure = std::string("an evaluation threw: ") + e.what();
  }
  if (!result.failure.empty()) log.report(result.failure);
  return result;
}

}  // namespace morphodev
