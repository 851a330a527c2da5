#pragma once

/// @file
/// The one meaning of a thread count in morphodev (every --threads option and
/// RunOptions::threads): N > 0 is N worker threads; 0 is every core this process may run on,
/// TBB's default concurrency, which honours the CPU affinity mask (taskset, a container's
/// cpuset). Results do not depend on it.

#include <cstddef>

#include <tbb/global_control.h>
#include <tbb/info.h>

namespace morphodev {

/// Help text of every --threads option.
inline constexpr const char* kThreadsHelp =
    "Worker threads (0, the default: every core this process may run on)";

/// The number of worker threads a requested count stands for: itself if > 0, else every core
/// this process may run on.
inline int worker_threads(int requested) {
  return requested > 0 ? requested : tbb::info::default_concurrency();
}

/// Limits TBB to worker_threads(requested) threads while it lives.
class WorkerThreads {
 public:
  /// Starts the limit.
  explicit WorkerThreads(int requested)
      : count_(worker_threads(requested)),
        limit_(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(count_)) {}

  /// The number of worker threads.
  int count() const { return count_; }

 private:
  int count_;
  tbb::global_control limit_;
};

}  // namespace morphodev
