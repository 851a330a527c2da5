#pragma once

/// @file
/// Every NEAT parameter, in snake_case, with the study's MultiNEAT values (docs/study.md#learner)
/// as defaults. Set from an experiment's `neat` object; unknown keys are errors.

#include <string>

#include <nlohmann/json.hpp>

namespace morphodev::neat {

/// Activation function of a neuron.
enum class Activation {
  /// 1 / (1 + exp(-slope x)), in [0, 1] (the study's, slope 1).
  unsigned_sigmoid,
  /// 2 / (1 + exp(-slope x)) - 1, in [-1, 1].
  signed_sigmoid,
  /// tanh(slope x), in [-1, 1].
  tanh,
  /// slope x.
  linear,
  /// max(0, slope x).
  relu,
};

/// The name used in JSON ("unsigned_sigmoid", ...).
const char* activation_name(Activation activation);
/// The activation called `name`; throws std::invalid_argument for an unknown name.
Activation activation_from_name(const std::string& name);

/// How a parent is chosen within its species (members sorted best first).
enum class ParentSelection {
  /// MultiNEAT 2018: uniform among the best floor(survival_rate * n) + 1 (a species of 2: both).
  uniform,
  /// Best of tournament_size draws (with replacement) among the best ceil(survival_rate * n).
  tournament,
  /// Fitness-proportional (minus the pool's lowest) among the best ceil(survival_rate * n).
  roulette,
};

/// How a mutated offspring chooses its mutations.
enum class MutationScheme {
  /// MultiNEAT: one operator, by roulette over the mutate_*_prob weights, drawn again while it
  /// fails.
  roulette,
  /// NEAT 2002's code: add-neuron with its probability, else add-link with its, else each other
  /// operator (weights, biases, removals) with its own; the child may stay unchanged.
  neat,
  /// Every operator independently with its own probability (add-link and weights may both act).
  independent,
};

/// The genomes of the first generation.
enum class InitialTopology {
  /// Every input linked to every output, no hidden neurons.
  minimal,
  /// Also initial_hidden_neurons hidden neurons, each linked from every input and to every
  /// output (a fixed topology when the structural mutations are off).
  hidden_layer,
  /// Minimal plus, per genome, a random number in [1, initial_hidden_neurons] of add-neuron and
  /// as many add-link mutations (NEAT 2002: "between 1 and 10 hidden neurons with random
  /// connectivity").
  random,
};

/// How fitness values <= 0 enter the offspring allocation.
enum class NonpositiveFitness {
  /// MultiNEAT: a fitness <= 0 counts as 1e-4.
  floor,
  /// Every fitness is shifted by the population's minimum when that is negative.
  shift,
};

/// What happens to a species that has not improved for more than species_dropoff_age
/// generations and does not hold the generation's best genome.
enum class StagnantSpecies {
  /// MultiNEAT: its shared fitness is multiplied by 1e-7 (so it rarely gets offspring).
  penalize,
  /// It gets no offspring.
  drop,
};

/// What the "severe" branch of the weight mutation does.
enum class SevereWeightMutation {
  /// MultiNEAT 2018: it computes new weights and stores none (the child is a clone).
  noop,
  /// Every touched link gets a new random weight.
  replace,
};

/// Every NEAT parameter. Names follow MultiNEAT's (CamelCase -> snake_case, "Treshold" spelt
/// "threshold"); defaults are the study's values (docs/study.md#learner; its MultiNEAT behaviours
/// in docs/neat.md) or, where the study is silent, MultiNEAT's defaults.
struct NeatParameters {
  // ---- population and speciation ----
  /// Individuals per generation.
  int population_size = 50;
  /// Adjust compat_threshold so that the number of species stays in [min_species, max_species].
  bool dynamic_compatibility = true;
  /// Fewer species than this lowers the threshold (dynamic compatibility).
  int min_species = 2;
  /// More species than this raises the threshold (dynamic compatibility).
  int max_species = 7;
  /// Keep the innovation database for the whole run (otherwise it is cleared every generation).
  bool innovations_forever = true;
  /// Initial compatibility threshold: a genome joins the first species whose representative is
  /// closer than this.
  double compat_threshold = 2.0;
  /// Step by which the dynamic threshold is raised or lowered.
  double compat_threshold_modifier = 0.1;
  /// Lowest value the dynamic threshold may take (MultiNEAT's default 0.1).
  double min_compat_threshold = 0.1;
  /// Highest value the dynamic threshold may take.
  double max_compat_threshold = 1000.0;
  /// The dynamic threshold is changed every this many generations.
  int compat_threshold_change_interval = 1;

  // ---- compatibility distance ----
  /// Weight of excess link genes.
  double excess_coeff = 1.0;
  /// Weight of disjoint link genes.
  double disjoint_coeff = 1.0;
  /// Weight of the mean absolute weight difference of matching links.
  double weight_diff_coeff = 2.0;
  /// The weight term compares each link's weight as its genome's last weight mutation left it,
  /// 0 for a link made since by add-neuron or given a shared weight (Stanley's NEAT code 1.2.1:
  /// the gene's mutation_num), instead of its current weight.
  bool compatibility_mutation_num = false;
  /// Weight of the mean absolute bias difference of matching neurons.
  double bias_diff_coeff = 2.0;
  /// Divide excess and disjoint counts by the larger genome's number of link genes (MultiNEAT's
  /// NormalizeGenomeSize, true by default there).
  bool normalize_genome_size = true;

  // ---- species ageing ----
  /// Species younger than this (in generations) get young_age_fitness_boost.
  int young_age_threshold = 5;
  /// Fitness multiplier of young species (1 = none).
  double young_age_fitness_boost = 1.0;
  /// A species that has not improved for more than this many generations is treated as
  /// stagnant_species says (unless it holds the generation's best individual).
  int species_dropoff_age = 50;
  /// The fate of a stagnant species.
  StagnantSpecies stagnant_species = StagnantSpecies::penalize;
  /// Offspring counts as Stanley's NEAT code makes them: each individual's expected offspring
  /// (its shared fitness over the mean) floored, the fractions carried from individual to
  /// individual (species in order, members by fitness) and added whenever the carry passes 1,
  /// one more to the species expecting the most if the total falls short. Otherwise the
  /// species' quotas are rounded by largest remainder.
  bool offspring_fraction_carry = false;
  /// A species' best must exceed its previous best by more than this to count as improvement.
  double stagnation_delta = 0.0;
  /// Shared-fitness multiplier of a stagnant species (stagnant_species "penalize"; MultiNEAT:
  /// 1e-7; Stanley's NEAT code: 0.01).
  double stagnation_penalty = 1e-7;
  /// The species holding the generation's best individual is never stagnant (MultiNEAT). false:
  /// it is penalized like any other (Stanley's NEAT code; only with stagnant_species "penalize").
  bool stagnation_spares_best = true;
  /// Species older than this get old_age_penalty.
  int old_age_threshold = 30;
  /// Fitness multiplier of old species (1 = none).
  double old_age_penalty = 1.0;
  /// Whether kill_worst_species_each and kill_worst_age act (the study's MultiNEAT read them
  /// nowhere).
  bool kill_worst_species = false;
  /// Every this many generations the worst species older than kill_worst_age is removed
  /// (0 = never; only with kill_worst_species).
  int kill_worst_species_each = 20;
  /// Minimum age of a species to be killed as the worst.
  int kill_worst_age = 40;
  /// When the population's best fitness has not risen for this many generations, only the two
  /// species with the best champions reproduce, half the offspring each, all from their
  /// champion (one clone, the rest with mutated weights or, one in five, an added link), and
  /// their stagnation counts restart: the "delta coding" of Stanley's NEAT code, which uses
  /// species_dropoff_age + 5. 0 = off.
  int population_stagnation_age = 0;

  // ---- reproduction ----
  /// Fraction of each species (the best) allowed to be parents.
  double survival_rate = 0.3;
  /// Probability that an offspring is made by crossover (else by mutation of one parent).
  double crossover_rate = 0.6;
  /// Probability that a crossover is multipoint (else averaging).
  double multipoint_crossover_rate = 0.5;
  /// Probability that the second parent comes from another species.
  double interspecies_crossover_rate = 0.001;
  /// Draws of the second parent within the species, stopping at one that differs from the first
  /// (8); if all draws hit the first parent the child is its mutated copy. Stanley's NEAT code: 1.
  int mate_draws = 8;
  /// Probability that an offspring of crossover is also mutated.
  double overall_mutation_rate = 0.1;
  /// How parents are chosen within a species.
  ParentSelection parent_selection = ParentSelection::uniform;
  /// How fitness values <= 0 count in the offspring allocation.
  NonpositiveFitness nonpositive_fitness = NonpositiveFitness::floor;
  /// Contestants per tournament (parent_selection "tournament"; drawn with replacement).
  int tournament_size = 4;
  /// Fraction of each species copied unchanged (rounded up; at least the champion).
  double elite_fraction = 0.02;
  /// Species with fewer members copy nobody unchanged (NEAT 2002: champions of species of more
  /// than five).
  int champion_min_species_size = 1;
  /// Species given fewer offspring copy nobody unchanged (Stanley's NEAT code: the champion is
  /// copied when its species gets more than five offspring). 0: no such condition.
  int champion_min_offspring = 0;
  /// Probability that a link gene disabled in either parent is disabled in the child.
  double disabled_gene_inherit_prob = 0.75;

  // ---- structural mutation ----
  /// How a mutated offspring chooses its mutations.
  MutationScheme mutation_scheme = MutationScheme::roulette;
  /// The genomes of the first generation.
  InitialTopology initial_topology = InitialTopology::minimal;
  /// Hidden neurons of the initial topology (hidden_layer: exactly; random: at most).
  int initial_hidden_neurons = 0;
  /// Relative probability of the add-link mutation.
  double mutate_add_link_prob = 0.5;
  /// Probability that an added link starts at the bias input.
  double mutate_add_link_from_bias_prob = 0.0;
  /// Relative probability of the remove-link mutation.
  double mutate_rem_link_prob = 0.01;
  /// Relative probability of the add-neuron (split a link) mutation.
  double mutate_add_neuron_prob = 0.5;
  /// Add-neuron may split a link that starts at the bias input (MultiNEAT never does).
  bool split_bias_links = false;
  /// Add-neuron erases the split link (MultiNEAT) instead of keeping it disabled (NEAT 2002).
  bool erase_split_link = true;
  /// In a genome of fewer links than this, add-neuron splits the oldest eligible link: it walks
  /// the links in innovation order and takes each eligible one with probability 0.7 (NEAT 2002's
  /// released code: 15). 0: any eligible link, uniformly.
  int split_oldest_below = 0;
  /// Relative probability of removing a hidden neuron with one input and one output link.
  double mutate_rem_simple_neuron_prob = 0.0;
  /// Probability that an added link is recurrent (closes a cycle).
  double recurrent_prob = 0.1;
  /// Probability that a recurrent link is a self-loop.
  double recurrent_loop_prob = 0.01;
  /// Attempts to find a new link before add-link gives up.
  int link_tries = 32;
  /// Attempts to find a link to split before add-neuron gives up.
  int neuron_tries = 64;
  /// Recurrent links may be split by add-neuron.
  bool split_recurrent = true;
  /// Self-loops may be split by add-neuron.
  bool split_looped_recurrent = true;

  // ---- weight and bias mutation ----
  /// Relative probability of the weight mutation.
  double mutate_weights_prob = 0.5;
  /// Probability that a weight mutation is "severe" (see severe_weight_mutation).
  double mutate_weights_severe_prob = 0.1;
  /// What a severe weight mutation does.
  SevereWeightMutation severe_weight_mutation = SevereWeightMutation::noop;
  /// Per-link probability that a weight mutation touches the link.
  double weight_mutation_rate = 0.9;
  /// Probability that a touched link (not severe) gets a new random weight instead of a
  /// perturbation (MultiNEAT's WeightReplacementRate).
  double weight_replacement_rate = 0.2;
  /// Touched links among this newest fraction of a genome's links (by innovation, never the
  /// initial ones) are always replaced (MultiNEAT: 0.2; 0 = off).
  double weight_replace_newest_fraction = 0.2;
  /// mutation_scheme "neat", after the weight mutation: probability of toggling one random
  /// link (an enabled one is disabled only if its source has another enabled outgoing link;
  /// Stanley's NEAT code, p2nv.ne: 0.1).
  double mutate_toggle_enable_prob = 0.0;
  /// mutation_scheme "neat", after the toggle: probability of enabling the first disabled link
  /// (Stanley's NEAT code, p2nv.ne: 0.05).
  double mutate_gene_reenable_prob = 0.0;
  /// Stanley's NEAT code's weight mutation instead of the rules above (weight_mutation_rate,
  /// weight_replacement_rate, weight_replace_newest_fraction, severe_weight_mutation unused):
  /// with probability mutate_weights_severe_prob (the code: 0.5) it is severe and each link is
  /// perturbed with 70 %, replaced with 20 %; otherwise, in a genome of 10 links or more, each of
  /// the last 20 % of links (in gene order) is perturbed with 50 %, replaced with 20 %, and every
  /// other link is perturbed. Replacements draw uniform(-p, p) with p = weight_mutation_max_power.
  bool weight_mutation_neat_code = false;
  /// A perturbation adds uniform(-p, p) with p = this.
  double weight_mutation_max_power = 1.0;
  /// A replacement draws uniform(-p, p) with p = this.
  double weight_replacement_max_power = 1.0;
  /// A link added by mutation draws its weight uniformly in [-r, r] with r = this (Stanley's
  /// NEAT code: 1); 0: r = weight_replacement_max_power.
  double new_link_weight_range = 0.0;
  /// A link that several genomes add in one generation gets the weight the first of them drew
  /// (Stanley's NEAT code 1.2.1 keeps the weight in the generation's innovation record).
  bool new_link_weight_shared = false;
  /// Add-link counts a link into or out of an output as recurrent (Stanley's NEAT code): a
  /// feed-forward new link never touches an output, the recurrent_prob branch may.
  bool output_links_recurrent = false;
  /// Links are told apart by their recurrent flag, as in Stanley's NEAT code: a new link may
  /// run beside one between the same two neurons when add-link classifies it the other way
  /// (with output_links_recurrent: a recurrent link beside a feed-forward link into an output),
  /// gets its own innovation number, and carries add-link's classification as its flag.
  bool parallel_recurrent_links = false;
  /// Weights are clamped to [-max_weight, max_weight].
  double max_weight = 10.0;
  /// Initial genomes draw their weights uniformly in [-init_weight_range, init_weight_range].
  double init_weight_range = 1.0;
  /// Relative probability of the neuron bias mutation.
  double mutate_neuron_biases_prob = 0.1;
  /// Per-neuron probability that a bias mutation touches the neuron.
  double bias_mutation_rate = 0.5;
  /// A bias perturbation adds uniform(-p, p) with p = this.
  double bias_mutation_max_power = 1.0;
  /// Lowest neuron bias.
  double min_neuron_bias = -10.0;
  /// Highest neuron bias.
  double max_neuron_bias = 10.0;
  /// Initial genomes' neuron biases are uniform in [-init_bias_range, init_bias_range].
  double init_bias_range = 0.0;

  // ---- neurons ----
  /// Activation function of hidden neurons.
  Activation hidden_activation = Activation::unsigned_sigmoid;
  /// Activation function of output neurons.
  Activation output_activation = Activation::unsigned_sigmoid;
  /// Slope of every activation function.
  double activation_slope = 1.0;
  /// Networks add each neuron's bias to its input sum (MultiNEAT's Activate() does not; the
  /// study's bias genes only entered the compatibility distance).
  bool neuron_bias_in_activation = false;

  /// Reads a `neat` object: every key optional (default), unknown keys and wrong types/ranges
  /// are errors. Checks cross-field constraints too (min_species <= max_species, ...).
  /// @throws morphodev::InputError with file and pointer (pointer = base_pointer + "/key").
  static NeatParameters from_json(const nlohmann::json& object, const std::string& file,
                                  const std::string& base_pointer);
  /// All parameters, defaults included (for the resolved experiment.json).
  nlohmann::json to_json() const;
  /// Checks ranges and cross-field constraints of parameters set in code.
  /// @throws morphodev::InputError naming the first offending parameter (file empty).
  void validate() const;
};

}  // namespace morphodev::neat
