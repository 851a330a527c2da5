#include "morphodev/neat/benchmarks.hpp"
#include "morphodev/neat/rng.hpp"
#include "morphodev/neat/seeds.hpp"

namespace morphodev::neat::bench {
namespace {

/// What the three 2002 tasks share: NEAT's original operators expressed in MultiNEAT terms.
NeatParameters paper_2002() {
  NeatParameters p;
  p.population_size = 150;
  p.dynamic_compatibility = false;
  p.compat_threshold = 3.0;
  p.excess_coeff = 1.0;
  p.disjoint_coeff = 1.0;
  p.weight_diff_coeff = 0.4;
  p.bias_diff_coeff = 0.0;
  p.normalize_genome_size = false;
  p.species_dropoff_age = 15;
  p.young_age_fitness_boost = 1.0;
  p.old_age_penalty = 1.0;
  p.kill_worst_species_each = 0;
  p.survival_rate = 0.2;
  p.crossover_rate = 0.75;
  p.interspecies_crossover_rate = 0.001;
  p.overall_mutation_rate = 0.8;
  p.multipoint_crossover_rate = 1.0;
  p.parent_selection = ParentSelection::tournament;
  p.tournament_size = 1;  // uniform choice among the best ceil(20 %), as in NEAT
  p.nonpositive_fitness = NonpositiveFitness::shift;
  p.stagnant_species = StagnantSpecies::drop;
  p.min_compat_threshold = 0.2;
  p.elite_fraction = 0.0;
  p.mutate_add_neuron_prob = 0.03;
  p.split_bias_links = true;
  p.erase_split_link = false;
  p.mutate_add_link_prob = 0.05;
  p.mutate_rem_link_prob = 0.0;
  p.mutate_rem_simple_neuron_prob = 0.0;
  p.mutate_weights_prob = 0.8;
  p.mutate_weights_severe_prob = 0.1;
  p.severe_weight_mutation = SevereWeightMutation::replace;
  p.weight_mutation_rate = 0.9;
  p.weight_replacement_rate = 0.0;
  p.weight_replace_newest_fraction = 0.0;
  p.weight_mutation_max_power = 2.5;
  p.weight_replacement_max_power = 2.5;
  p.max_weight = 8.0;
  p.mutate_neuron_biases_prob = 0.0;
  p.recurrent_prob = 0.0;
  p.recurrent_loop_prob = 0.0;
  p.hidden_activation = Activation::unsigned_sigmoid;
  p.output_activation = Activation::unsigned_sigmoid;
  p.activation_slope = 4.9;
  p.neuron_bias_in_activation = true;
  return p;
}

}  // namespace

NeatParameters xor_parameters() {
  // Tuned on XOR (docs/neat-benchmarks.md): the paper's add-link value for large populations,
  // larger weight steps, every offspring mutated, 40 % of each species may be parents.
  NeatParameters p = paper_2002();
  p.mutate_add_link_prob = 0.3;
  p.weight_mutation_max_power = 4.0;
  p.weight_replacement_max_power = 4.0;
  p.overall_mutation_rate = 1.0;
  p.survival_rate = 0.4;
  return p;
}

NeatParameters pole_parameters() {
  return paper_2002();
}

NeatParameters pole_nv_parameters() {
  // The paper's larger-population setting: 1,000 genomes, c3 = 3, threshold 4, add-link 0.3;
  // recurrent links are needed to estimate the missing velocities.
  NeatParameters p = paper_2002();
  p.population_size = 1000;
  p.weight_diff_coeff = 3.0;
  p.compat_threshold = 4.0;
  p.mutate_add_link_prob = 0.3;  // the paper's value for large populations
  p.recurrent_prob = 0.5;
  p.recurrent_loop_prob = 0.3;
  return p;
}

std::uint64_t run_seed(std::uint64_t seed, int run) {
  return derive_seed(seed, static_cast<std::uint64_t>(run));
}

}  // namespace morphodev::neat::bench
