#pragma once

/// @file
/// A NEAT population with MultiNEAT's generational semantics. Fitness values come from outside,
/// so evaluations may run in any order, on any thread or process, with identical results.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphodev/neat/genome.hpp"
#include "morphodev/neat/innovation_database.hpp"
#include "morphodev/neat/parameters.hpp"
#include "morphodev/neat/rng.hpp"
#include "morphodev/neat/species.hpp"

namespace morphodev::neat {

/// Figures of one evaluated generation.
struct GenerationStats {
  /// The generation these figures describe (0 for the initial population).
  int generation = 0;
  /// Best fitness of the generation.
  double best = 0.0;
  /// Mean fitness.
  double mean = 0.0;
  /// Median fitness.
  double median = 0.0;
  /// First quartile (linear interpolation, as numpy's default).
  double q25 = 0.0;
  /// Third quartile.
  double q75 = 0.0;
  /// Species the generation was divided into.
  int species = 0;
  /// Evaluations so far, this generation's included (cumulative).
  long long evaluations = 0;
  /// Neurons (all kinds) of the generation's best genome.
  int best_neurons = 0;
  /// Enabled links of the generation's best genome.
  int best_links = 0;
  /// Compatibility threshold the generation was speciated with.
  double compat_threshold = 0.0;
};

/// Offspring counts by Stanley's NEAT code (offspring_fraction_carry): expected[s] holds the
/// expected offspring of species s's members in the order visited (empty: the species gets
/// none). Each value is floored and its fraction carried on, the carry adding an offspring
/// whenever it exceeds 1; if the total falls short of size, the species with the most (the
/// last of equals) gets one more, and all of them if it is still short.
std::vector<int> carried_offspring_counts(const std::vector<std::vector<double>>& expected,
                                          int size);

/// A population: genomes of the current generation, their species, the innovation database and
/// the random generator. Deterministic for a given seed and sequence of fitness values.
class Population {
 public:
  /// num_inputs includes the bias input (the last input is the bias neuron). Initial genomes:
  /// every input linked to every output, no hidden neurons, weights uniform in +-1.
  /// @throws morphodev::InputError on invalid parameters, std::invalid_argument on sizes < 1.
  Population(const NeatParameters& parameters, int num_inputs, int num_outputs, std::uint64_t seed);
  /// 0 for the initial population.
  int generation() const { return generation_; }
  /// This generation's individuals, to be evaluated in any order on any thread by the caller.
  const std::vector<Genome>& genomes() const { return genomes_; }
  /// Sets the fitness of genome `index` (finite). Calls for distinct indices may run on
  /// different threads at once. @throws std::out_of_range, std::invalid_argument.
  void set_fitness(std::size_t index, double fitness);
  /// The fitness set for genome `index` (NaN while unset).
  double fitness(std::size_t index) const { return fitness_.at(index); }
  /// Requires every fitness set. Records the evaluated generation's figures, updates the best
  /// ever, shares fitness, reproduces, speciates, adjusts the threshold; generation() + 1.
  /// @throws std::logic_error when a fitness is missing.
  GenerationStats epoch();
  /// Best genome evaluated so far. @throws std::logic_error before the first epoch().
  const Genome& best_ever() const;
  /// Its fitness (-infinity before the first epoch()).
  double best_ever_fitness() const { return best_ever_fitness_; }
  /// The generation it was evaluated in (-1 before the first epoch()).
  int best_ever_generation() const { return best_ever_generation_; }
  /// Current species.
  std::size_t species_count() const { return species_.size(); }
  /// Current species, by id.
  const std::vector<Species>& species() const { return species_; }
  /// Current compatibility threshold.
  double compat_threshold() const { return compat_threshold_; }
  /// The parameters.
  const NeatParameters& parameters() const { return parameters_; }
  /// The innovation database.
  const InnovationDatabase& innovations() const { return innovations_; }
  /// Evaluations consumed by the epochs so far.
  long long evaluations() const { return evaluations_; }
  /// Everything needed to continue bit-identically: parameters, genomes, fitness set so far,
  /// species, innovation database, RNG state, generation, threshold, best ever.
  nlohmann::json checkpoint() const;
  /// The population saved by checkpoint(). @throws morphodev::InputError on malformed data.
  static Population restore(const nlohmann::json& checkpoint, const std::string& file = "");

 private:
  Population() = default;
  void speciate();
  /// Offspring per species; expects each species' members sorted best first, as epoch() does.
  std::vector<int> offspring_counts(const std::vector<bool>& eligible,
                                   const std::vector<bool>& stagnant) const;
  std::size_t parent_pool(std::size_t species_size) const;
  std::size_t select(const Species& s, std::size_t pool);
  Genome reproduce_one(std::size_t species_index, std::size_t pool);

  NeatParameters parameters_;
  int num_inputs_ = 0;
  int num_outputs_ = 0;
  int generation_ = 0;
  long long evaluations_ = 0;
  double compat_threshold_ = 0.0;
  int next_species_id_ = 0;
  Rng rng_;
  InnovationDatabase innovations_;
  std::vector<Genome> genomes_;
  std::vector<double> fitness_;
  std::vector<Species> species_;
  Genome best_ever_;
  double best_ever_fitness_ = -std::numeric_limits<double>::infinity();
  int best_ever_generation_ = -1;
  int population_stagnation_ = 0;  // generations since the best ever last rose
};

}  // namespace morphodev::neat
