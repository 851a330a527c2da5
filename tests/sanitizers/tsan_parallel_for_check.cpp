// ThreadSanitizer check of threads::parallel_for and tools/tsan.supp (TSan builds only).
//   tsan_parallel_for_check clean: bodies read the caller's data and write their own slots,
//       the caller reads the slots afterwards: TSan must stay silent.
//   tsan_parallel_for_check race: the two bodies also write one shared counter at the same
//       time: TSan must report that race.
// The two bodies meet before they work (relaxed atomics, which order nothing for TSan), so
// they overlap whenever TBB gives them two threads.
#include <tbb/blocked_range.h>
#include <tbb/partitioner.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

#include "morphodev/parallel_for.hpp"

namespace {

/// Waits (at most a second) until `count` bodies have arrived.
void meet(std::atomic<int>& arrived, int count) {
  arrived.fetch_add(1, std::memory_order_relaxed);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while (arrived.load(std::memory_order_relaxed) < count &&
         std::chrono::steady_clock::now() < give_up) {
    std::this_thread::yield();
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || (std::strcmp(argv[1], "clean") != 0 && std::strcmp(argv[1], "race") != 0)) {
    std::fprintf(stderr, "usage: tsan_parallel_for_check clean|race\n");
    return 2;
  }
  const bool race = std::strcmp(argv[1], "race") == 0;
  double total = 0.0;
  long shared = 0;
  for (int round = 0; round < 20; ++round) {
    std::vector<double> input(1000);
    for (int i = 0; i < 1000; ++i) input[i] = i + round;  // written by the caller
    std::vector<double> output(2, 0.0);
    std::atomic<int> arrived{0};
    morphodev::threads::parallel_for(
        tbb::blocked_range<int>(0, 2, 1),
        [&](const tbb::blocked_range<int>& r) {
          meet(arrived, 2);
          for (int k = r.begin(); k != r.end(); ++k) {
            for (int i = k * 500; i < (k + 1) * 500; ++i) output[k] += input[i];
            if (race) ++shared;  // both bodies, unordered: a data race
          }
        },
        tbb::simple_partitioner());
    total += output[0] + output[1];  // read by the caller after the loop
  }
  std::printf("total %.0f shared %ld\n", total, shared);
  return 0;
}
