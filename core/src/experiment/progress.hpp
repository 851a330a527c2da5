#pragma once

#include <chrono>
#include <mutex>
#include <string>

namespace morphodev {

/// The pace of one run since it started here: evaluations per second, and the time the
/// evaluations left would take at that pace.
class RunPace {
 public:
  /// Starts the clock.
  RunPace() : start_(std::chrono::steady_clock::now()) {}
  /// Counts evaluations done.
  void add(int evaluations) { evaluations_ += evaluations; }
  /// Evaluations per second so far (0 before any).
  double rate() const;
  /// Seconds the evaluations left would take at rate(); -1 when unknown.
  double seconds_left(double evaluations_left) const;

 private:
  std::chrono::steady_clock::time_point start_;
  long long evaluations_ = 0;
};

/// Progress of a long job on stderr: a live status line on a terminal, a plain log line now
/// and then otherwise, nothing when disabled. Safe to call from concurrent runs.
class Progress {
 public:
  /// Detects whether stderr is a terminal.
  explicit Progress(bool enabled);
  ~Progress();

  /// Reports the state after a generation.
  void generation(const std::string& experiment, int run, int runs, int generation,
                  int generations, double best_so_far, double evaluations_per_second,
                  double seconds_left);
  /// Reports a finished run.
  void run_done(const std::string& experiment, int run, int runs, double final_best,
                double best_ever);
  /// Prints a message on its own line.
  void message(const std::string& text);

 private:
  void clear_line();
  bool enabled_;
  bool terminal_;
  bool line_open_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point last_log_;
};

}  // namespace morphodev
