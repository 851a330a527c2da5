#include <catch2/catch.hpp>

#include "morphodev/errors.hpp"
#include "morphodev/neat/parameters.hpp"

using morphodev::InputError;
using morphodev::neat::NeatParameters;

namespace {
/// The pointer of the single problem an InputError reports for `object`.
std::string problem_pointer(const nlohmann::json& object) {
  try {
    NeatParameters::from_json(object, "exp.json", "/neat");
  } catch (const InputError& e) {
    REQUIRE(e.problems().size() >= 1);
    REQUIRE(e.problems()[0].file == "exp.json");
    return e.problems()[0].pointer;
  }
  return "<no error>";
}
}  // namespace

TEST_CASE("parameters: defaults are the study's MultiNEAT values") {
  const NeatParameters p;
  CHECK(p.population_size == 50);
  CHECK(p.dynamic_compatibility);
  CHECK(p.min_species == 2);
  CHECK(p.max_species == 7);
  CHECK(p.compat_threshold == 2.0);
  CHECK(p.compat_threshold_modifier == 0.1);
  CHECK(p.innovations_forever);
  CHECK(p.young_age_threshold == 5);
  CHECK(p.species_dropoff_age == 50);
  CHECK(p.old_age_threshold == 30);
  CHECK(p.kill_worst_age == 40);
  CHECK(p.kill_worst_species_each == 20);
  CHECK(p.survival_rate == 0.3);
  CHECK(p.crossover_rate == 0.6);
  CHECK(p.multipoint_crossover_rate == 0.5);
  CHECK(p.interspecies_crossover_rate == 0.001);
  CHECK(p.overall_mutation_rate == 0.1);
  CHECK(p.parent_selection == morphodev::neat::ParentSelection::uniform);
  CHECK(p.elite_fraction == 0.02);
  CHECK(p.recurrent_prob == 0.1);
  CHECK(p.recurrent_loop_prob == 0.01);
  CHECK(p.mutate_add_link_prob == 0.5);
  CHECK(p.mutate_rem_link_prob == 0.01);
  CHECK(p.mutate_add_neuron_prob == 0.5);
  CHECK(p.mutate_rem_simple_neuron_prob == 0.0);
  CHECK(p.mutate_weights_prob == 0.5);
  CHECK(p.mutate_weights_severe_prob == 0.1);
  CHECK(p.weight_mutation_rate == 0.9);
  CHECK(p.max_weight == 10.0);
  CHECK(p.mutate_neuron_biases_prob == 0.1);
  CHECK(p.min_neuron_bias == -10.0);
  CHECK(p.max_neuron_bias == 10.0);
  CHECK(p.excess_coeff == 1.0);
  CHECK(p.disjoint_coeff == 1.0);
  CHECK(p.weight_diff_coeff == 2.0);
  CHECK(p.bias_diff_coeff == 2.0);
}

TEST_CASE("parameters: an empty object gives the defaults and to_json round-trips") {
  const NeatParameters d;
  REQUIRE(NeatParameters::from_json(nlohmann::json::object(), "f", "").to_json() == d.to_json());
  NeatParameters p;
  p.population_size = 77;
  p.compat_threshold = 0.1 + 0.2;  // not exactly representable in decimal
  p.parent_selection = morphodev::neat::ParentSelection::roulette;
  p.hidden_activation = morphodev::neat::Activation::tanh;
  const auto text = p.to_json().dump();
  const NeatParameters q = NeatParameters::from_json(nlohmann::json::parse(text), "f", "");
  REQUIRE(q.to_json() == p.to_json());
  REQUIRE(q.compat_threshold == p.compat_threshold);
  REQUIRE(q.hidden_activation == morphodev::neat::Activation::tanh);
}

TEST_CASE("parameters: an unknown key is an error naming its pointer") {
  REQUIRE(problem_pointer({{"population_size", 10}, {"populaton_size", 10}}) ==
          "/neat/populaton_size");
}

TEST_CASE("parameters: wrong types are errors") {
  REQUIRE(problem_pointer({{"population_size", 10.5}}) == "/neat/population_size");
  REQUIRE(problem_pointer({{"dynamic_compatibility", 1}}) == "/neat/dynamic_compatibility");
  REQUIRE(problem_pointer({{"crossover_rate", "0.5"}}) == "/neat/crossover_rate");
  REQUIRE(problem_pointer({{"hidden_activation", "sigmoid"}}) == "/neat/hidden_activation");
  REQUIRE(problem_pointer({{"parent_selection", "best"}}) == "/neat/parent_selection");
  REQUIRE(problem_pointer({{"stagnant_species", true}}) == "/neat/stagnant_species");
  REQUIRE_THROWS_AS(NeatParameters::from_json(nlohmann::json::array(), "f", "/neat"), InputError);
}

TEST_CASE("parameters: out-of-range and inconsistent values are errors") {
  REQUIRE(problem_pointer({{"population_size", 0}}) == "/neat/population_size");
  REQUIRE(problem_pointer({{"survival_rate", 1.5}}) == "/neat/survival_rate");
  REQUIRE(problem_pointer({{"min_species", 9}, {"max_species", 3}}) == "/neat/min_species");
  REQUIRE(problem_pointer({{"min_neuron_bias", 1.0}, {"max_neuron_bias", -1.0}}) ==
          "/neat/min_neuron_bias");
}
