// Checks that morphodev computes MultiNEAT's networks exactly: evolves MultiNEAT populations
// with the study's parameters (a fitness that needs no physics, so structure grows as in a
// run) and, for every genome, drives MultiNEAT's own NeuralNetwork and morphodev's Network
// built from the imported genome through the study's 30 control steps (Flush, the inputs
// 2 sin(k) and 1, Activate twice), comparing the outputs. Exit 0 only when every output is
// equal, bit for bit.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "NeuralNetwork.h"
#include "Population.h"
#include "morphodev/neat/network.hpp"
#include "multineat_study.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: multineat_check_networks SEED GENERATIONS\n");
    return 2;
  }
  const int seed = std::atoi(argv[1]);
  const int generations = std::atoi(argv[2]);
  NEAT::Parameters params = multineat_study::study_parameters();
  NEAT::Genome seed_genome(0, 2, 0, 8, false, NEAT::UNSIGNED_SIGMOID, NEAT::UNSIGNED_SIGMOID, 1,
                           params, 0);
  NEAT::Population pop(seed_genome, params, true, 1.0, seed);
  pop.m_RNG.Seed(seed);
  double largest_difference = 0.0;
  long genomes = 0, recurrent_links = 0;
  std::size_t largest_genome = 0;
  for (int generation = 0; generation < generations; ++generation) {
    for (NEAT::Species& species : pop.m_Species) {
      for (NEAT::Genome& g : species.m_Individuals) {
        const morphodev::neat::Genome genome =
            morphodev::neat::to_morphodev_genome(multineat_study::to_imported(g), {}, "multineat");
        morphodev::neat::Network ours(genome, false);
        NEAT::NeuralNetwork theirs;
        g.BuildPhenotype(theirs);
        double fitness = 5.0;
        for (int k = 0; k < 30; ++k) {
          std::vector<double> inputs = {2.0 * std::sin(1.0 * k), 1.0};
          theirs.Flush();
          theirs.Input(inputs);
          theirs.Activate();
          theirs.Activate();
          const std::vector<double> expected = theirs.Output();
          ours.flush();
          ours.set_inputs(inputs.data(), inputs.size());
          ours.activate();
          ours.activate();
          for (std::size_t o = 0; o < expected.size(); ++o) {
            largest_difference =
                std::max(largest_difference, std::fabs(expected[o] - ours.outputs()[o]));
            fitness += expected[o] * (o % 2 ? 1.0 : -1.0) * std::sin(0.7 * k + o);
          }
        }
        for (const NEAT::LinkGene& link : g.m_LinkGenes) recurrent_links += link.IsRecurrent();
        largest_genome = std::max(largest_genome, g.m_NeuronGenes.size());
        ++genomes;
        g.SetFitness(std::max(0.0, fitness));
        g.SetEvaluated();
      }
    }
    pop.Epoch();
  }
  std::printf(
      "seed %d: %ld genomes, up to %zu neurons, %ld recurrent links; largest output "
      "difference %.3g\n",
      seed, genomes, largest_genome, recurrent_links, largest_difference);
  return largest_difference == 0.0 ? 0 : 1;
}
