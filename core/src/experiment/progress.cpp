#include "progress.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

namespace morphodev {

namespace {

std::string format_duration(double seconds) {
  if (!(seconds >= 0.0)) return "?";
  const long total = static_cast<long>(seconds + 0.5);
  char buffer[32];
  if (total >= 3600) {
    std::snprintf(buffer, sizeof(buffer), "%ldh%02ldm", total / 3600, (total / 60) % 60);
  } else if (total >= 60) {
    std::snprintf(buffer, sizeof(buffer), "%ldm%02lds", total / 60, total % 60);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%lds", total);
  }
  return buffer;
}

}  // namespace

double RunPace::rate() const {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  return elapsed > 0.0 ? static_cast<double>(evaluations_) / elapsed : 0.0;
}

double RunPace::seconds_left(double evaluations_left) const {
  const double pace = rate();
  return pace > 0.0 ? evaluations_left / pace : -1.0;
}

Progress::Progress(bool enabled)
    : enabled_(enabled), terminal_(isatty(fileno(stderr)) != 0),
      last_log_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { clear_line(); }

void Progress::clear_line() {
  if (line_open_) {
    std::cerr << "\r\033[K" << std::flush;
    line_open_ = false;
  }
}

void Progress::generation(const std::string& experiment, int run, int runs, int generation,
                          int generations, double best_so_far, double evaluations_per_second,
                          double seconds_left) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  char line[256];
  std::snprintf(line, sizeof(line), "%s  run %d/%d  generation %d/%d  best %.4f  %.0f eval/s  %s left",
                experiment.c_str(), run, runs, generation, generations, best_so_far,
                evaluations_per_second, format_duration(seconds_left).c_str());
  if (terminal_) {
    std::cerr << "\r\033[K" << line << std::flush;
    line_open_ = true;
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (now - last_log_ >= std::chrono::seconds(30) || generation == generations) {
    std::cerr << line << '\n';
    last_log_ = now;
  }
}

void Progress::run_done(const std::string& experiment, int run, int runs, double final_best,
                        double best_ever) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  clear_line();
  char line[256];
  std::snprintf(line, sizeof(line), "%s  run %d/%d done  final best %.4f  best ever %.4f",
                experiment.c_str(), run, runs, final_best, best_ever);
  std::cerr << line << '\n';
}

void Progress::message(const std::string& text) {
  if (!enabled_) return;
  const std::lock_guard<std::mutex> lock(mutex_);
  clear_line();
  std::cerr << text << '\n';
}

}  // namespace morphodev
