#include <chrono>

#include "morphodev/neat/benchmarks.hpp"
#include "morphodev/neat/network.hpp"
#include "morphodev/neat/population.hpp"
#include "unsolved.hpp"

namespace morphodev::neat::bench {

double xor_fitness(const Genome& genome, bool& solved) {
  static constexpr double kPatterns[4][4] = {
      {0, 0, 1, 0}, {0, 1, 1, 1}, {1, 0, 1, 1}, {1, 1, 1, 0}};  // a, b, bias, a xor b
  Network net(genome);
  double error = 0.0;
  solved = true;
  for (const auto& pattern : kPatterns) {
    net.flush();
    net.set_inputs(pattern, 3);
    net.settle();
    const double out = net.outputs()[0];
    error += std::abs(out - pattern[3]);
    solved = solved && ((out >= 0.5) == (pattern[3] > 0.5));
  }
  return (4.0 - error) * (4.0 - error);
}

RunResult run_xor(const NeatParameters& parameters, std::uint64_t seed, int max_generations) {
  Population pop(parameters, 3, 1, seed);
  RunResult result;
  result.seed = seed;
  for (int g = 0; g < max_generations; ++g) {
    const auto& genomes = pop.genomes();
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      bool solved = false;
      pop.set_fitness(i, xor_fitness(genomes[i], solved));
      if (solved && !result.solved) {
        result.solved = true;
        result.evaluations = pop.evaluations() + static_cast<long long>(i) + 1;
        result.generations = g + 1;
        result.hidden = genomes[i].num_hidden();
        result.links = genomes[i].num_links();
        result.solution = genomes[i];
      }
    }
    if (result.solved) return result;
    pop.epoch();
  }
  return unsolved(result, pop, max_generations);
}

EpochTiming time_epochs(const NeatParameters& parameters, std::uint64_t seed, int generations) {
  Population pop(parameters, 3, 1, seed);
  EpochTiming timing;
  timing.population_size = parameters.population_size;
  timing.generations = generations;
  double total = 0.0;
  for (int g = 0; g < generations; ++g) {
    for (std::size_t i = 0; i < pop.genomes().size(); ++i) {
      bool solved = false;
      pop.set_fitness(i, xor_fitness(pop.genomes()[i], solved));
    }
    const auto start = std::chrono::steady_clock::now();
    pop.epoch();
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  timing.mean_seconds = generations > 0 ? total / generations : 0.0;
  for (const Genome& g : pop.genomes()) {
    timing.final_max_neurons = std::max(timing.final_max_neurons, g.num_neurons());
  }
  return timing;
}

}  // namespace morphodev::neat::bench
