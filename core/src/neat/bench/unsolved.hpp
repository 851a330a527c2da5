#pragma once

#include "morphodev/neat/benchmarks.hpp"
#include "morphodev/neat/population.hpp"

namespace morphodev::neat::bench {

/// Fills a run's result when no solution was found within max_generations: every evaluation
/// spent, and the last best genome for inspection.
inline RunResult unsolved(RunResult result, const Population& population, int max_generations) {
  result.evaluations = population.evaluations();
  result.generations = max_generations;
  result.solution = population.best_ever();
  result.hidden = result.solution.num_hidden();
  result.links = result.solution.num_links();
  return result;
}

}  // namespace morphodev::neat::bench
