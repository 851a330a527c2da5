#include "morphodev/neat/parameters.hpp"

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "morphodev/errors.hpp"

namespace morphodev::neat {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// One value of an enumerated parameter and its JSON name.
template <class E>
struct Choice {
  E value;
  const char* name;
};
constexpr Choice<Activation> kActivations[] = {
    {Activation::unsigned_sigmoid, "unsigned_sigmoid"},
    {Activation::signed_sigmoid, "signed_sigmoid"},
    {Activation::tanh, "tanh"},
    {Activation::linear, "linear"},
    {Activation::relu, "relu"},
};
constexpr Choice<ParentSelection> kParentSelections[] = {
    {ParentSelection::uniform, "uniform"},
    {ParentSelection::tournament, "tournament"},
    {ParentSelection::roulette, "roulette"},
};
constexpr Choice<MutationScheme> kMutationSchemes[] = {
    {MutationScheme::roulette, "roulette"},
    {MutationScheme::neat, "neat"},
    {MutationScheme::independent, "independent"},
};
constexpr Choice<InitialTopology> kInitialTopologies[] = {
    {InitialTopology::minimal, "minimal"},
    {InitialTopology::hidden_layer, "hidden_layer"},
    {InitialTopology::random, "random"},
};
constexpr Choice<NonpositiveFitness> kNonpositiveFitness[] = {
    {NonpositiveFitness::floor, "floor"},
    {NonpositiveFitness::shift, "shift"},
};
constexpr Choice<StagnantSpecies> kStagnantSpecies[] = {
    {StagnantSpecies::penalize, "penalize"},
    {StagnantSpecies::drop, "drop"},
};
constexpr Choice<SevereWeightMutation> kSevereWeightMutations[] = {
    {SevereWeightMutation::noop, "noop"},
    {SevereWeightMutation::replace, "replace"},
};
const auto& choices(Activation) { return kActivations; }
const auto& choices(ParentSelection) { return kParentSelections; }
const auto& choices(NonpositiveFitness) { return kNonpositiveFitness; }
const auto& choices(MutationScheme) { return kMutationSchemes; }
const auto& choices(InitialTopology) { return kInitialTopologies; }
const auto& choices(StagnantSpecies) { return kStagnantSpecies; }
const auto& choices(SevereWeightMutation) { return kSevereWeightMutations; }

template <class E>
const char* choice_name(E value) {
  for (const auto& c : choices(value)) {
    if (c.value == value) return c.name;
  }
  return "?";
}

/// Calls visitor(name, member, min, max) once per parameter, in declaration order. Ints and
/// doubles carry their closed range; bools and enumerations carry none.
template <class P, class V>
void for_each_field(P& p, V&& v) {
  v("population_size", p.population_size, 1, 1000000);
  v("dynamic_compatibility", p.dynamic_compatibility);
  v("min_species", p.min_species, 1, 1000000);
  v("max_species", p.max_species, 1, 1000000);
  v("innovations_forever", p.innovations_forever);
  v("compat_threshold", p.compat_threshold, 0.0, kInf);
  v("compat_threshold_modifier", p.compat_threshold_modifier, 0.0, kInf);
  v("min_compat_threshold", p.min_compat_threshold, 0.0, kInf);
  v("max_compat_threshold", p.max_compat_threshold, 0.0, kInf);
  v("compat_threshold_change_interval", p.compat_threshold_change_interval, 1, 1000000);
  v("excess_coeff", p.excess_coeff, 0.0, kInf);
  v("disjoint_coeff", p.disjoint_coeff, 0.0, kInf);
  v("weight_diff_coeff", p.weight_diff_coeff, 0.0, kInf);
  v("compatibility_mutation_num", p.compatibility_mutation_num);
  v("bias_diff_coeff", p.bias_diff_coeff, 0.0, kInf);
  v("normalize_genome_size", p.normalize_genome_size);
  v("young_age_threshold", p.young_age_threshold, 0, 1000000);
  v("young_age_fitness_boost", p.young_age_fitness_boost, 0.0, kInf);
  v("species_dropoff_age", p.species_dropoff_age, 0, 1000000);
  v("stagnant_species", p.stagnant_species);
  v("offspring_fraction_carry", p.offspring_fraction_carry);
  v("stagnation_delta", p.stagnation_delta, 0.0, kInf);
  v("stagnation_penalty", p.stagnation_penalty, 0.0, 1.0);
  v("stagnation_spares_best", p.stagnation_spares_best);
  v("old_age_threshold", p.old_age_threshold, 0, 1000000);
  v("old_age_penalty", p.old_age_penalty, 0.0, kInf);
  v("kill_worst_species", p.kill_worst_species);
  v("kill_worst_species_each", p.kill_worst_species_each, 0, 1000000);
  v("kill_worst_age", p.kill_worst_age, 0, 1000000);
  v("population_stagnation_age", p.population_stagnation_age, 0, 1000000);
  v("survival_rate", p.survival_rate, 0.0, 1.0);
  v("crossover_rate", p.crossover_rate, 0.0, 1.0);
  v("multipoint_crossover_rate", p.multipoint_crossover_rate, 0.0, 1.0);
  v("interspecies_crossover_rate", p.interspecies_crossover_rate, 0.0, 1.0);
  v("mate_draws", p.mate_draws, 0, 1000000);
  v("overall_mutation_rate", p.overall_mutation_rate, 0.0, 1.0);
  v("parent_selection", p.parent_selection);
  v("nonpositive_fitness", p.nonpositive_fitness);
  v("tournament_size", p.tournament_size, 1, 1000000);
  v("elite_fraction", p.elite_fraction, 0.0, 1.0);
  v("champion_min_species_size", p.champion_min_species_size, 0, 1000000);
  v("champion_min_offspring", p.champion_min_offspring, 0, 1000000);
  v("disabled_gene_inherit_prob", p.disabled_gene_inherit_prob, 0.0, 1.0);
  v("mutation_scheme", p.mutation_scheme);
  v("initial_topology", p.initial_topology);
  v("initial_hidden_neurons", p.initial_hidden_neurons, 0, 1000);
  v("mutate_add_link_prob", p.mutate_add_link_prob, 0.0, kInf);
  v("mutate_add_link_from_bias_prob", p.mutate_add_link_from_bias_prob, 0.0, 1.0);
  v("mutate_rem_link_prob", p.mutate_rem_link_prob, 0.0, kInf);
  v("mutate_add_neuron_prob", p.mutate_add_neuron_prob, 0.0, kInf);
  v("split_bias_links", p.split_bias_links);
  v("erase_split_link", p.erase_split_link);
  v("split_oldest_below", p.split_oldest_below, 0, 1000000);
  v("mutate_rem_simple_neuron_prob", p.mutate_rem_simple_neuron_prob, 0.0, kInf);
  v("recurrent_prob", p.recurrent_prob, 0.0, 1.0);
  v("recurrent_loop_prob", p.recurrent_loop_prob, 0.0, 1.0);
  v("link_tries", p.link_tries, 1, 1000000);
  v("neuron_tries", p.neuron_tries, 1, 1000000);
  v("split_recurrent", p.split_recurrent);
  v("split_looped_recurrent", p.split_looped_recurrent);
  v("mutate_weights_prob", p.mutate_weights_prob, 0.0, kInf);
  v("mutate_weights_severe_prob", p.mutate_weights_severe_prob, 0.0, 1.0);
  v("severe_weight_mutation", p.severe_weight_mutation);
  v("weight_mutation_neat_code", p.weight_mutation_neat_code);
  v("mutate_toggle_enable_prob", p.mutate_toggle_enable_prob, 0.0, 1.0);
  v("mutate_gene_reenable_prob", p.mutate_gene_reenable_prob, 0.0, 1.0);
  v("weight_mutation_rate", p.weight_mutation_rate, 0.0, 1.0);
  v("weight_replacement_rate", p.weight_replacement_rate, 0.0, 1.0);
  v("weight_replace_newest_fraction", p.weight_replace_newest_fraction, 0.0, 1.0);
  v("weight_mutation_max_power", p.weight_mutation_max_power, 0.0, kInf);
  v("weight_replacement_max_power", p.weight_replacement_max_power, 0.0, kInf);
  v("new_link_weight_range", p.new_link_weight_range, 0.0, kInf);
  v("new_link_weight_shared", p.new_link_weight_shared);
  v("output_links_recurrent", p.output_links_recurrent);
  v("parallel_recurrent_links", p.parallel_recurrent_links);
  v("max_weight", p.max_weight, 0.0, kInf);
  v("init_weight_range", p.init_weight_range, 0.0, kInf);
  v("mutate_neuron_biases_prob", p.mutate_neuron_biases_prob, 0.0, kInf);
  v("bias_mutation_rate", p.bias_mutation_rate, 0.0, 1.0);
  v("bias_mutation_max_power", p.bias_mutation_max_power, 0.0, kInf);
  v("min_neuron_bias", p.min_neuron_bias, -kInf, kInf);
  v("max_neuron_bias", p.max_neuron_bias, -kInf, kInf);
  v("init_bias_range", p.init_bias_range, 0.0, kInf);
  v("hidden_activation", p.hidden_activation);
  v("output_activation", p.output_activation);
  v("activation_slope", p.activation_slope, -kInf, kInf);
  v("neuron_bias_in_activation", p.neuron_bias_in_activation);
}

std::string range_text(double lo, double hi) {
  auto num = [](double x) {
    if (std::isinf(x)) return std::string(x > 0 ? "inf" : "-inf");
    nlohmann::json j = x;
    return j.dump();
  };
  return "[" + num(lo) + ", " + num(hi) + "]";
}

/// Reads one key from the JSON object into the struct, collecting problems.
struct Reader {
  const nlohmann::json& object;
  const std::string& file;
  const std::string& base;
  std::vector<Problem>& problems;
  std::set<std::string>& known;

  const nlohmann::json* find(const char* name) {
    known.insert(name);
    auto it = object.find(name);
    return it == object.end() ? nullptr : &*it;
  }
  void fail(const char* name, const std::string& message) {
    problems.push_back(Problem{file, base + "/" + name, message});
  }
  void operator()(const char* name, int& value, int lo, int hi) {
    const nlohmann::json* j = find(name);
    if (!j) return;
    if (!j->is_number_integer()) return fail(name, "expected an integer");
    const auto v = j->get<long long>();
    if (v < lo || v > hi) {
      return fail(name, "expected an integer in " + range_text(lo, hi) + ", got " + j->dump());
    }
    value = static_cast<int>(v);
  }
  void operator()(const char* name, double& value, double lo, double hi) {
    const nlohmann::json* j = find(name);
    if (!j) return;
    if (!j->is_number()) return fail(name, "expected a number");
    const double v = j->get<double>();
    if (!(v >= lo && v <= hi)) {
      return fail(name, "expected a number in " + range_text(lo, hi) + ", got " + j->dump());
    }
    value = v;
  }
  void operator()(const char* name, bool& value) {
    const nlohmann::json* j = find(name);
    if (!j) return;
    if (!j->is_boolean()) return fail(name, "expected true or false");
    value = j->get<bool>();
  }
  template <class E>
  std::enable_if_t<std::is_enum<E>::value> operator()(const char* name, E& value) {
    const nlohmann::json* j = find(name);
    if (!j) return;
    std::string names;
    for (const auto& c : choices(value)) names += (names.empty() ? "" : ", ") + std::string(c.name);
    if (j->is_string()) {
      for (const auto& c : choices(value)) {
        if (j->get<std::string>() == c.name) {
          value = c.value;
          return;
        }
      }
      return fail(name, "expected one of " + names + ", got " + j->dump());
    }
    fail(name, "expected one of " + names);
  }
};

struct Writer {
  nlohmann::json& out;
  template <class T, class... Range>
  void operator()(const char* name, const T& value, Range...) {
    if constexpr (std::is_enum<T>::value) {
      out[name] = choice_name(value);
    } else {
      out[name] = value;
    }
  }
};

void check_cross_fields(const NeatParameters& p, const std::string& file, const std::string& base,
                        std::vector<Problem>& problems) {
  auto fail = [&](const char* name, const std::string& message) {
    problems.push_back(Problem{file, base + "/" + name, message});
  };
  if (p.min_species > p.max_species) fail("min_species", "expected min_species <= max_species");
  if (p.min_compat_threshold > p.max_compat_threshold) {
    fail("min_compat_threshold", "expected min_compat_threshold <= max_compat_threshold");
  }
  if (p.min_neuron_bias > p.max_neuron_bias) {
    fail("min_neuron_bias", "expected min_neuron_bias <= max_neuron_bias");
  }
  if (p.mutate_add_link_prob + p.mutate_rem_link_prob + p.mutate_add_neuron_prob +
          p.mutate_rem_simple_neuron_prob + p.mutate_weights_prob + p.mutate_neuron_biases_prob <=
      0.0) {
    fail("mutate_weights_prob", "expected at least one mutation probability > 0");
  }
  if (p.mutation_scheme != MutationScheme::roulette) {
    const std::pair<const char*, double> probabilities[] = {
        {"mutate_add_link_prob", p.mutate_add_link_prob},
        {"mutate_rem_link_prob", p.mutate_rem_link_prob},
        {"mutate_add_neuron_prob", p.mutate_add_neuron_prob},
        {"mutate_rem_simple_neuron_prob", p.mutate_rem_simple_neuron_prob},
        {"mutate_weights_prob", p.mutate_weights_prob},
        {"mutate_neuron_biases_prob", p.mutate_neuron_biases_prob}};
    for (const auto& [name, value] : probabilities) {
      if (value > 1.0) fail(name, "expected a probability <= 1 with this mutation_scheme");
    }
  }
}

}  // namespace

const char* activation_name(Activation activation) {
  for (const auto& a : kActivations) {
    if (a.value == activation) return a.name;
  }
  throw std::invalid_argument("unknown activation");
}


Activation activation_from_name(const std::string& name) {
  for (const auto& a : kActivations) {
    if (name == a.name) return a.value;
  }
  throw std::invalid_argument("unknown activation \"" + name + "\"");
}

NeatParameters NeatParameters::from_json(const nlohmann::json& object, const std::string& file,
                                         const std::string& base_pointer) {
  if (!object.is_object()) {
    throw InputError(file, base_pointer, "expected an object of NEAT parameters");
  }
  NeatParameters p;
  std::vector<Problem> problems;
  std::set<std::string> known;
  for_each_field(p, Reader{object, file, base_pointer, problems, known});
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (!known.count(it.key())) {
      problems.push_back(Problem{file, base_pointer + "/" + it.key(), "unknown NEAT parameter"});
    }
  }
  if (problems.empty()) check_cross_fields(p, file, base_pointer, problems);
  if (!problems.empty()) throw InputError(std::move(problems));
  return p;
}

nlohmann::json NeatParameters::to_json() const {
  nlohmann::json out = nlohmann::json::object();
  for_each_field(*this, Writer{out});
  return out;
}

void NeatParameters::validate() const {
  // Round trip through JSON so that code-set values get exactly the same checks as files.
  (void)from_json(to_json(), "", "");
}

}  // namespace morphodev::neat
