#pragma once

/// @file
/// A NEAT genome: neuron genes (input, bias, hidden, output; a bias value and an activation
/// function each) and link genes (innovation number, endpoints, weight, enabled, recurrent),
/// with the mutation, crossover and compatibility-distance operators.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphodev/neat/parameters.hpp"

namespace morphodev::neat {

class InnovationDatabase;
class Rng;

/// Role of a neuron.
enum class NeuronType { input, bias, hidden, output };

/// The JSON name of a neuron type ("input", "bias", "hidden", "output").
const char* neuron_type_name(NeuronType type);

/// One neuron gene. Ids: inputs 0..I-1 (the last input is the bias), outputs I..I+O-1, hidden
/// neurons get ids from the innovation database.
struct NeuronGene {
  /// Unique within a genome; the same split of the same link gives the same id in every genome.
  int id = 0;
  /// Role.
  NeuronType type = NeuronType::hidden;
  /// Added to the weighted input sum before the activation function (unused by inputs).
  double bias = 0.0;
  /// Activation function (unused by inputs).
  Activation activation = Activation::unsigned_sigmoid;
  /// Slope of the activation function (MultiNEAT's activation A parameter).
  double slope = 1.0;
  /// Field-wise equality (exact doubles).
  bool operator==(const NeuronGene& o) const {
    return id == o.id && type == o.type && bias == o.bias && activation == o.activation &&
           slope == o.slope;
  }
};

/// One link gene.
struct LinkGene {
  /// Historical marking: the same (from, to) pair has the same number in the whole run (with
  /// parallel_recurrent_links: the same pair and recurrent flag).
  int innovation = 0;
  /// Source neuron id.
  int from = 0;
  /// Target neuron id (never an input).
  int to = 0;
  /// Connection weight.
  double weight = 0.0;
  /// Disabled genes are inherited but not expressed in the network.
  bool enabled = true;
  /// The link closed a cycle (or is a self-loop) when it was created; with
  /// parallel_recurrent_links, add-link's classification (also links into or out of outputs
  /// under output_links_recurrent).
  bool recurrent = false;
  /// With compatibility_mutation_num: the weight the compatibility distance compares when it is
  /// not the current one (a link made after its genome's last weight mutation); unset otherwise.
  std::optional<double> mutation_num;
  /// The weight the compatibility distance compares under compatibility_mutation_num.
  double compared_weight() const { return mutation_num.value_or(weight); }
  /// Field-wise equality (exact doubles).
  bool operator==(const LinkGene& o) const {
    return innovation == o.innovation && from == o.from && to == o.to && weight == o.weight &&
           enabled == o.enabled && recurrent == o.recurrent && mutation_num == o.mutation_num;
  }
};

/// A genome. Neurons are kept sorted by id, links by innovation number.
class Genome {
 public:
  /// An empty genome (no neurons); mostly for containers and from_json.
  Genome() = default;

  /// The initial genome: every input (the last one is the bias) linked to every output, no
  /// hidden neurons, weights uniform in +-init_weight_range, output biases uniform in
  /// +-init_bias_range. num_inputs includes the bias input.
  static Genome minimal(int num_inputs, int num_outputs, const NeatParameters& parameters,
                        InnovationDatabase& innovations, Rng& rng);

  /// Neuron genes, sorted by id.
  const std::vector<NeuronGene>& neurons() const { return neurons_; }
  /// Link genes, sorted by innovation.
  const std::vector<LinkGene>& links() const { return links_; }
  /// Input neurons, the bias input included.
  int num_inputs() const;
  /// Output neurons.
  int num_outputs() const;
  /// Hidden neurons.
  int num_hidden() const;
  /// Enabled links.
  int num_links() const;
  /// All neurons (inputs, bias, outputs, hidden).
  int num_neurons() const { return static_cast<int>(neurons_.size()); }
  /// The neuron with this id, or nullptr.
  const NeuronGene* find_neuron(int id) const;
  /// A link gene (enabled or not) from -> to exists.
  bool has_link(int from, int to) const;
  /// A link gene (enabled or not) from -> to with this recurrent flag exists.
  bool has_link(int from, int to, bool recurrent) const;
  /// A link gene (enabled or not) with this innovation number exists.
  bool has_innovation(int innovation) const;

  /// Adds a neuron gene, keeping id order. @throws std::invalid_argument on a duplicate id.
  void add_neuron(const NeuronGene& neuron);
  /// Adds a link gene, keeping innovation order. @throws std::invalid_argument when an
  /// endpoint is missing, the target is an input, or the innovation or a link with the same
  /// pair and recurrent flag already exists.
  void add_link(const LinkGene& link);

  /// Adds one new link (recurrent with recurrent_prob, a self-loop with recurrent_loop_prob of
  /// those); false when no free pair was found in link_tries attempts.
  bool mutate_add_link(const NeatParameters& p, InnovationDatabase& innovations, Rng& rng);
  /// Deletes one random enabled link, then any hidden neuron left without links.
  bool mutate_remove_link(Rng& rng);
  /// Splits a random enabled link a->b (not from the bias unless split_bias_links): erases it
  /// (erase_split_link) or disables it, adds neuron n, links a->n (weight 1) and n->b (the old
  /// weight).
  bool mutate_add_neuron(const NeatParameters& p, InnovationDatabase& innovations, Rng& rng);
  /// Removes a hidden neuron with exactly one incoming and one outgoing link, joining its ends
  /// (re-enabling the link between them if it exists, else adding it with the outgoing weight).
  bool mutate_remove_simple_neuron(InnovationDatabase& innovations, Rng& rng);
  /// Touches each link with weight_mutation_rate (at least one): replaces its weight when it is
  /// among the newest weight_replace_newest_fraction or with weight_replacement_rate, else
  /// perturbs it. With mutate_weights_severe_prob the mutation is severe: every touched link is
  /// replaced, or nothing changes (severe_weight_mutation). Clamps to +-max_weight.
  /// weight_mutation_neat_code: Stanley's NEAT code's rule instead (see NeatParameters).
  bool mutate_weights(const NeatParameters& p, Rng& rng);
  /// Toggles one random link; an enabled one only if its source has another enabled link out.
  void mutate_toggle_enable(Rng& rng);
  /// Enables the first disabled link, if any.
  void mutate_reenable();
  /// Perturbs each hidden/output bias with bias_mutation_rate, at least one; clamps to the range.
  bool mutate_biases(const NeatParameters& p, Rng& rng);
  /// Adds `count` hidden neurons, each linked from every input and to every output (weights
  /// uniform in +-init_weight_range); the same ids and innovations in every genome.
  void add_hidden_layer(int count, const NeatParameters& p, InnovationDatabase& innovations,
                        Rng& rng);
  /// Mutates by mutation_scheme. roulette (MultiNEAT): one operator chosen by roulette over the
  /// mutate_*_prob values, drawn again (up to 20 times) while it could not change the genome.
  /// neat: add-neuron, else add-link, else the others, each with its probability. independent:
  /// every operator with its probability.
  void mutate(const NeatParameters& p, InnovationDatabase& innovations, Rng& rng);

  /// Crossover of two parents. Matching link genes (same innovation) come from either parent at
  /// random (multipoint) or have their weights averaged (averaging); disjoint and excess genes
  /// come from the fitter parent (on equal fitness the one with fewer links, then `a`). A gene
  /// disabled in either parent is disabled with disabled_gene_inherit_prob. The child's neurons
  /// are the fitter parent's, matching biases picked or averaged the same way.
  static Genome crossover(const Genome& a, double fitness_a, const Genome& b, double fitness_b,
                          bool multipoint, const NeatParameters& p, Rng& rng);

  /// Compatibility distance: excess_coeff*E/N + disjoint_coeff*D/N + weight_diff_coeff*W +
  /// bias_diff_coeff*B, with W the mean absolute weight difference of matching links, B that of
  /// the biases of matching hidden/output neurons, N the larger link count if
  /// normalize_genome_size (else 1).
  double distance(const Genome& other, const NeatParameters& p) const;

  /// The genome as JSON (schemas/genome.schema.json).
  nlohmann::json to_json() const;
  /// A genome from JSON; checks the schema's rules and the genome's invariants.
  /// @throws morphodev::InputError naming file, pointer and what was expected.
  static Genome from_json(const nlohmann::json& j, const std::string& file = "",
                          const std::string& pointer = "");
  /// Checks the invariants (sorted unique ids and innovations, endpoints exist, no link into an
  /// input, inputs then bias first). @throws std::logic_error when broken.
  void check() const;
  /// Gene-wise equality.
  bool operator==(const Genome& o) const { return neurons_ == o.neurons_ && links_ == o.links_; }
  /// Gene-wise inequality.
  bool operator!=(const Genome& o) const { return !(*this == o); }

 private:
  bool reaches(int start, int goal) const;
  void remove_orphan_hidden();
  /// mutate_weights with weight_mutation_neat_code (see NeatParameters).
  void mutate_weights_neat_code(const NeatParameters& p, bool severe, Rng& rng);
  std::vector<NeuronGene> neurons_;
  std::vector<LinkGene> links_;
};

}  // namespace morphodev::neat
