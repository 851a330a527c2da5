// The one quantile (numpy's default "linear" definition) and the one meaning of a thread count.

#include <algorithm>
#include <vector>

#include <tbb/info.h>
#include <catch2/catch.hpp>

#include "morphodev/experiment/worker_threads.hpp"
#include "morphodev/neat/quantile.hpp"

using morphodev::neat::quantile;
using morphodev::neat::quantile_of_sorted;

TEST_CASE("quantile interpolates linearly between the closest ranks, as numpy.percentile") {
  // numpy.percentile([1, 2, 3, 4], [0, 25, 50, 75, 100]) == [1, 1.75, 2.5, 3.25, 4]
  const std::vector<double> four{4.0, 1.0, 3.0, 2.0};
  CHECK(quantile(four, 0.0) == 1.0);
  CHECK(quantile(four, 0.25) == Approx(1.75));
  CHECK(quantile(four, 0.5) == Approx(2.5));
  CHECK(quantile(four, 0.75) == Approx(3.25));
  CHECK(quantile(four, 1.0) == 4.0);
  // An odd count: the median is the middle value, quartiles fall on ranks.
  const std::vector<double> five{0.9, 0.1, 0.5, 0.7, 0.2};
  CHECK(quantile(five, 0.5) == 0.5);
  CHECK(quantile(five, 0.25) == 0.2);
  CHECK(quantile(five, 0.75) == 0.7);
  CHECK(quantile({3.0}, 0.3) == 3.0);
  CHECK(quantile({}, 0.5) == 0.0);
}

TEST_CASE("quantile of unsorted values equals quantile_of_sorted of the sorted ones") {
  const std::vector<double> values{0.31, -2.0, 7.5, 0.0, 1e-3, 4.25, 4.25};
  std::vector<double> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  for (double q : {0.0, 0.1, 0.25, 0.5, 0.6, 0.75, 1.0}) {
    CHECK(quantile(values, q) == quantile_of_sorted(sorted, q));
  }
}

TEST_CASE("a thread count of 0 means every core the process may run on") {
  CHECK(morphodev::worker_threads(3) == 3);
  CHECK(morphodev::worker_threads(0) == tbb::info::default_concurrency());
  CHECK(morphodev::worker_threads(0) >= 1);
  const morphodev::WorkerThreads workers(0);
  CHECK(workers.count() == tbb::info::default_concurrency());
}
