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

#include "Genome.h"
#include "Parameters.h"
#include "Population.h"
#include "morphodev/experiment/config.hpp"
#include "morphodev/experiment/evaluator.hpp"
#include "morphodev/neat/multineat_import.hpp"
#include "morphodev/plugin_registry.hpp"

namespace {

/// The parameters the study's Python sets (config/evolution_config.py of the authors'
/// repository), in its order; everything else keeps MultiNEAT's default.
NEAT::Parameters study_parameters() {
  NEAT::Parameters p;
  p.PopulationSize = 50;
  p.DynamicCompatibility = true;
  p.MinSpecies = 2;
  p.MaxSpecies = 7;
  p.InnovationsForever = true;
  p.YoungAgeTreshold = 5;
  p.YoungAgeFitnessBoost = 1.0;
  p.SpeciesMaxStagnation = 50;  // the Python binding's SpeciesDropoffAge
  p.StagnationDelta = 0.0;
  p.OldAgeTreshold = 30;
  p.OldAgePenalty = 1.0;
  p.KillWorstAge = 40;
  p.SurvivalRate = 0.3;
  p.CrossoverRate = 0.6;
  p.KillWorstSpeciesEach = 20;
  p.OverallMutationRate = 0.1;
  p.MultipointCrossoverRate = 0.5;
  p.RouletteWheelSelection = false;
  p.InterspeciesCrossoverRate = 0.001;
  p.DetectCompetetiveCoevolutionStagnation = true;
  p.RecurrentProb = 0.1;
  p.SplitRecurrent = true;
  p.MutateAddLinkProb = 0.5;
  p.RecurrentLoopProb = 0.01;
  p.MutateRemLinkProb = 0.01;
  p.MutateAddNeuronProb = 0.5;
  p.SplitLoopedRecurrent = false;
  p.MutateAddLinkFromBiasProb = 0.0;
  p.MutateRemSimpleNeuronProb = 0.0;
  p.MutateWeightsProb = 0.5;
  p.MutateWeightsSevereProb = 0.1;
  p.WeightMutationRate = 0.9;
  p.WeightMutationMaxPower = 1.0;
  p.WeightReplacementMaxPower = 1.0;
  p.MutateActivationAProb = 0.0;
  p.MutateActivationBProb = 0.0;
  p.ActivationAMutationMaxPower = 0.0;
  p.ActivationBMutationMaxPower = 0.0;
  p.TimeConstantMutationMaxPower = 0.0;
  p.BiasMutationMaxPower = 1.0;
  p.MutateNeuronTimeConstantsProb = 0.0;
  p.MutateNeuronBiasesProb = 0.1;
  p.MaxWeight = 10.0;
  p.MinNeuronBias = -10.0;
  p.MaxNeuronBias = 10.0;
  p.EliteFraction = 0.02;
  p.ExcessCoeff = 1.0;
  p.DisjointCoeff = 1.0;
  p.BiasDiffCoeff = 2.0;
  p.CompatTreshold = 2.0;
  p.WeightDiffCoeff = 2.0;
  p.ActivationADiffCoeff = 0.0;
  p.ActivationBDiffCoeff = 0.0;
  p.TimeConstantDiffCoeff = 0.0;
  p.CompatTresholdModifier = 0.1;
  p.ActivationFunctionDiffCoeff = 0.0;
  p.CompatTreshChangeInterval_Generations = 1;
  p.MinActivationA = 1.0;
  p.MaxActivationA = 1.0;
  p.MinActivationB = 0.0;
  p.MaxActivationB = 0.0;
  p.ActivationFunction_Tanh_Prob = 0.0;
  p.ActivationFunction_SignedStep_Prob = 0.0;
  p.ActivationFunction_SignedSigmoid_Prob = 0.0;
  p.ActivationFunction_UnsignedSigmoid_Prob = 1.0;
  return p;
}

/// The genome as morphodev's importer reads it from a MultiNEAT archive.
morphodev::neat::MultiNeatGenome to_imported(NEAT::Genome& g) {
  morphodev::neat::MultiNeatGenome out;
  out.format = "archive";
  out.id = static_cast<int>(g.GetID());
  for (const NEAT::NeuronGene& n : g.m_NeuronGenes) {
    morphodev::neat::MultiNeatNeuron m;
    m.id = n.ID();
    m.type = static_cast<int>(n.Type());
    m.a = n.m_A;
    m.b = n.m_B;
    m.time_constant = n.m_TimeConstant;
    m.bias = n.m_Bias;
    m.activation = static_cast<int>(n.m_ActFunction);
    m.split_y = n.SplitY();
    out.neurons.push_back(m);
  }
  for (const NEAT::LinkGene& l : g.m_LinkGenes) {
    morphodev::neat::MultiNeatLink m;
    m.from = l.FromNeuronID();
    m.to = l.ToNeuronID();
    m.innovation = l.InnovationID();
    m.recurrent = l.IsRecurrent();
    m.weight = l.GetWeight();
    out.links.push_back(m);
  }
  out.num_inputs = static_cast<int>(g.NumInputs());
  out.num_outputs = static_cast<int>(g.NumOutputs());
  return out;
}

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

  NEAT::Parameters params = study_parameters();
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
            morphodev::neat::to_morphodev_genome(to_imported(g), {}, "multineat");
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
