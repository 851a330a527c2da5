#include "morphodev/neat/benchmarks.hpp"
#include "morphodev/neat/rng.hpp"
#include "morphodev/neat/seeds.hpp"

#include <stdexcept>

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

NeatParameters neat_2002_parameters(bool large_population) {
  // The paper's settings (section 4): population 150; c1 = c2 = 1, c3 = 0.4, threshold 3 (the
  // larger population: c3 = 3, threshold 4, add-link 0.3); stagnant species (15 generations)
  // do not reproduce; champions of species of more than five copied; weights mutated in 80 %
  // of genomes, each perturbed (90 %) or replaced (10 %); disabled genes stay disabled with
  // 75 %; 25 % of offspring by mutation only; interspecies mating 0.001; add-node 0.03,
  // add-link 0.05; matching genes inherited randomly; sigmoid slope 4.9. Not in the paper:
  // survival 30 % (parents uniform among the best floor(0.3 n) + 1; its released code's files
  // use 20 % for XOR and double pole, 40 % for double pole without velocities; 30 % is the one
  // value for all three, measured in docs/neat-benchmarks.md). From its released code:
  // mutation power 2.5, weights capped at +-8, 80 % of mated offspring mutated, add-neuron
  // never splits a bias link and, in genomes of fewer than 15 links, prefers the oldest link;
  // after 20 generations without a new population record only the two best species reproduce.
  // Recurrent links (20 % of new links, half of them self-loops, as in the code) only for the
  // task that needs memory, double pole without velocities; XOR and double pole with
  // velocities evolve feed-forward networks (our choice: the paper does not say). The code lets a
  // structural mutation exclude the others (mutation_scheme "neat"); the profile follows the
  // text (each independently).
  NeatParameters p;
  p.population_size = large_population ? 1000 : 150;
  p.dynamic_compatibility = false;
  p.compat_threshold = large_population ? 4.0 : 3.0;
  p.excess_coeff = 1.0;
  p.disjoint_coeff = 1.0;
  p.weight_diff_coeff = large_population ? 3.0 : 0.4;
  p.bias_diff_coeff = 0.0;
  p.normalize_genome_size = false;
  p.species_dropoff_age = 15;
  p.stagnant_species = StagnantSpecies::drop;
  p.young_age_fitness_boost = 1.0;
  p.old_age_penalty = 1.0;
  p.kill_worst_species = false;
  p.kill_worst_species_each = 0;
  p.population_stagnation_age = 20;
  p.survival_rate = 0.3;
  p.parent_selection = ParentSelection::uniform;
  p.nonpositive_fitness = NonpositiveFitness::shift;
  p.crossover_rate = 0.75;
  p.interspecies_crossover_rate = 0.001;
  p.multipoint_crossover_rate = 1.0;  // "matching genes are inherited randomly"
  p.overall_mutation_rate = 0.8;
  p.elite_fraction = 0.0;
  p.champion_min_species_size = 6;
  p.disabled_gene_inherit_prob = 0.75;
  p.mutation_scheme = MutationScheme::independent;  // the paper's text: operators independent
  p.mutate_add_neuron_prob = 0.03;
  p.mutate_add_link_prob = large_population ? 0.3 : 0.05;
  p.split_bias_links = false;
  p.split_oldest_below = 15;
  p.erase_split_link = false;
  p.mutate_rem_link_prob = 0.0;
  p.mutate_rem_simple_neuron_prob = 0.0;
  p.mutate_weights_prob = 0.8;
  p.mutate_weights_severe_prob = 0.0;
  p.weight_mutation_rate = 1.0;
  p.weight_replacement_rate = 0.1;
  p.weight_replace_newest_fraction = 0.0;
  p.weight_mutation_max_power = 2.5;
  p.weight_replacement_max_power = 2.5;
  p.max_weight = 8.0;
  p.mutate_neuron_biases_prob = 0.0;
  p.recurrent_prob = large_population ? 0.2 : 0.0;
  p.recurrent_loop_prob = 0.5;
  p.hidden_activation = Activation::unsigned_sigmoid;
  p.output_activation = Activation::unsigned_sigmoid;
  p.activation_slope = 4.9;
  p.neuron_bias_in_activation = true;
  p.min_compat_threshold = 0.2;
  return p;
}

NeatParameters neat_2002_code_parameters(bool large_population) {
  // The paper's values as in neat_2002_parameters(), run by the mechanisms of its released
  // code (NEAT C++ 1.2.1, genome.cpp, species.cpp, population.cpp) where the two differ: a
  // structural mutation excludes the others; innovations matched within a generation; matching
  // weights averaged in 40 % of matings; a species' champion copied when it gets more than five
  // offspring; new links U(-1, 1); a link into or out of an output counts as recurrent, and a
  // recurrent link may run beside a feed-forward one; its weight mutation (severe in half);
  // stagnant species (the best too) penalised x0.01; the second parent drawn once; survival
  // 20 % (its XOR and double pole files); offspring from each genome's expected share, the
  // fractions carried on. Kept from the profile: add-neuron's oldest-first split of small
  // genomes (the list-based code the paper ran; 1.2.1 splits uniformly).
  NeatParameters p = neat_2002_parameters(large_population);
  p.mutation_scheme = MutationScheme::neat;
  p.innovations_forever = false;
  p.multipoint_crossover_rate = 0.6;
  p.champion_min_species_size = 0;
  p.champion_min_offspring = 6;
  p.new_link_weight_range = 1.0;
  p.output_links_recurrent = true;
  p.parallel_recurrent_links = true;
  p.weight_mutation_neat_code = true;
  p.mutate_weights_severe_prob = 0.5;
  p.stagnant_species = StagnantSpecies::penalize;
  p.stagnation_penalty = 0.01;
  p.stagnation_spares_best = false;
  p.mate_draws = 1;
  p.survival_rate = 0.2;
  p.offspring_fraction_carry = true;
  return p;
}

NeatParameters ablate(NeatParameters p, const std::string& component) {
  if (component == "mating") {
    p.crossover_rate = 0.0;
    p.interspecies_crossover_rate = 0.0;
  } else if (component == "speciation") {
    p.dynamic_compatibility = false;
    p.compat_threshold = 1e300;  // one species
    // NEAT 2002, 5.5: started from random topologies, or no structure would survive.
    p.initial_topology = InitialTopology::random;
    p.initial_hidden_neurons = 10;
  } else if (component == "growth") {
    p.initial_topology = InitialTopology::hidden_layer;
    p.initial_hidden_neurons = 10;
    p.mutate_add_neuron_prob = 0.0;
    p.mutate_add_link_prob = 0.0;
  } else if (component == "initial-topology") {
    p.initial_topology = InitialTopology::random;
    p.initial_hidden_neurons = 10;
  } else {
    throw std::invalid_argument("unknown component \"" + component + "\"");
  }
  return p;
}

std::uint64_t run_seed(std::uint64_t seed, int run) {
  return derive_seed(seed, static_cast<std::uint64_t>(run));
}

}  // namespace morphodev::neat::bench
