// The study's learner itself: MultiNEAT (peter-ch/MultiNEAT at commit 19b4262, built from a
// checkout the user supplies) with the study's parameters and seed genome, every genome
// evaluated by morphodev's Evaluator under one experiment (physics, robot, development,
// controller, fitness). One run per process; prints one CSV row per generation.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <numeric>
#include <string>
#include <vector>

#include "Population.h"
#include "morphodev/experiment/config.hpp"
#include "morphodev/experiment/evaluator.hpp"
#include "morphodev/plugin_registry.hpp"
#include "multineat_study.hpp"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: multineat_learner EXPERIMENT.json SEED GENERATIONS\n";
    return 2;
  }
  const std::string experiment = argv[1];
  const int seed = std::atoi(argv[2]);
  const int generations = std::atoi(argv[3]);
  const morphodev::PluginRegistry& plugins = morphodev::PluginRegistry::instance();
  const morphodev::ExperimentConfig config = morphodev::load_experiment(experiment, plugins);
  const morphodev::Evaluator evaluator(config, plugins);

  NEAT::Parameters params = multineat_study::study_parameters();
  // The study's call: Genome(0, inputs 2, hidden 0, outputs 8, FS_NEAT off, unsigned sigmoid
  // outputs and hidden, seed type 1, params, 0 layers); Population(genome, params, randomize
  // weights, range 1.0, seed), then pop.RNG.Seed(port).
  NEAT::Genome seed_genome(0, 2, 0, 8, false, NEAT::UNSIGNED_SIGMOID, NEAT::UNSIGNED_SIGMOID, 1,
                           params, 0);
  NEAT::Population pop(seed_genome, params, true, 1.0, seed);
  pop.m_RNG.Seed(seed);

  std::map<std::string, double> known;  // exact reuse: the same network gives the same fitness
  long long evaluations = 0, simulated = 0;
  std::printf("generation,best,mean,median,species,population,evaluations,simulated\n");
  for (int generation = 0; generation < generations; ++generation) {
    const morphodev::RobotInstance robot = evaluator.robot_at(generation);
    std::vector<double> fitness;
    for (NEAT::Species& species : pop.m_Species) {
      for (NEAT::Genome& g : species.m_Individuals) {
        const morphodev::neat::Genome genome =
            morphodev::neat::to_morphodev_genome(multineat_study::to_imported(g), {}, "multineat");
        const std::string key = genome.to_json().dump();
        auto hit = known.find(key);
        double f;
        if (hit != known.end()) {
          f = hit->second;
        } else {
          f = evaluator.evaluate(genome, robot).fitness;
          known.emplace(key, f);
          ++simulated;
        }
        ++evaluations;
        g.SetFitness(f);
        g.SetEvaluated();
        fitness.push_back(f);
      }
    }
    const double best = *std::max_element(fitness.begin(), fitness.end());
    const double mean = std::accumulate(fitness.begin(), fitness.end(), 0.0) / fitness.size();
    std::printf("%d,%.17g,%.17g,%.17g,%zu,%zu,%lld,%lld\n", generation, best, mean, median(fitness),
                pop.m_Species.size(), fitness.size(), evaluations, simulated);
    std::fflush(stdout);
    // A development condition changes the body each generation: nothing carries over.
    if (!(evaluator.morphology_at(generation + 1) == evaluator.morphology_at(generation))) {
      known.clear();
    }
    pop.Epoch();
  }
  return 0;
}
