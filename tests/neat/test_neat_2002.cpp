// NEAT 2002's own mechanisms (mutation scheme, species elitism, initial topologies) and the
// benchmark profile and ablations built on them.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <vector>

#include "morphodev/errors.hpp"
#include "morphodev/neat/benchmarks.hpp"
#include "morphodev/neat/genome.hpp"
#include "morphodev/neat/innovation_database.hpp"
#include "morphodev/neat/network.hpp"
#include "morphodev/neat/population.hpp"
#include "morphodev/neat/rng.hpp"

using namespace morphodev::neat;

namespace {

/// Whether every original link's weight changed, and how many links were added.
struct Outcome {
  bool weights_changed = false;
  int links_added = 0;
};

Outcome mutate_once(MutationScheme scheme, std::uint64_t seed) {
  NeatParameters p;
  p.mutation_scheme = scheme;
  p.mutate_add_neuron_prob = 0.0;
  p.mutate_add_link_prob = 1.0;
  p.mutate_rem_link_prob = 0.0;
  p.mutate_neuron_biases_prob = 0.0;
  p.mutate_weights_prob = 1.0;
  p.mutate_weights_severe_prob = 0.0;
  p.weight_mutation_rate = 1.0;
  p.weight_replacement_rate = 0.0;
  p.weight_replace_newest_fraction = 0.0;
  p.recurrent_prob = 0.0;
  p.link_tries = 10000;
  InnovationDatabase db(5);
  Rng rng(seed);
  Genome g = Genome::minimal(3, 2, p, db, rng);
  g.add_hidden_layer(1, p, db, rng);  // free feed-forward pairs left: output -> output
  const Genome before = g;
  g.mutate(p, db, rng);
  Outcome o;
  o.links_added = static_cast<int>(g.links().size() - before.links().size());
  o.weights_changed = true;
  for (const LinkGene& l : before.links()) {
    for (const LinkGene& m : g.links()) {
      if (m.innovation == l.innovation && m.weight == l.weight) o.weights_changed = false;
    }
  }
  return o;
}

}  // namespace

TEST_CASE("neat 2002: mutation_scheme independent adds a link and changes weights in one child") {
  int both = 0, link_only = 0, weights_only = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const Outcome independent = mutate_once(MutationScheme::independent, seed);
    both += independent.links_added == 1 && independent.weights_changed;
    const Outcome neat = mutate_once(MutationScheme::neat, seed);
    REQUIRE_FALSE(neat.weights_changed);  // a structural mutation excludes the others
    link_only += neat.links_added == 1;
    const Outcome roulette = mutate_once(MutationScheme::roulette, seed);
    REQUIRE((roulette.links_added == 0) == roulette.weights_changed);  // one operator
    weights_only += roulette.weights_changed;
  }
  REQUIRE(both == 20);
  REQUIRE(link_only == 20);
  REQUIRE(weights_only > 0);
  REQUIRE(weights_only < 20);
}

TEST_CASE("neat 2002: probabilities above 1 are refused outside the roulette scheme") {
  nlohmann::json j = {{"mutation_scheme", "neat"}, {"mutate_weights_prob", 2.0}};
  REQUIRE_THROWS_AS(NeatParameters::from_json(j, "f", "/neat"), morphodev::InputError);
  j["mutation_scheme"] = "roulette";
  REQUIRE_NOTHROW(NeatParameters::from_json(j, "f", "/neat"));
}

namespace {

/// Whether the best of one species of 5 (which gets all 5 offspring) survives one epoch
/// unchanged, with every mutated child differing from its parent.
bool champion_survives_epoch(int min_species_size, int min_offspring) {
  NeatParameters p;
  p.population_size = 5;
  p.dynamic_compatibility = false;
  p.compat_threshold = 1e9;  // one species of 5
  p.crossover_rate = 0.0;
  p.mutate_add_link_prob = p.mutate_add_neuron_prob = p.mutate_rem_link_prob = 0.0;
  p.mutate_neuron_biases_prob = 0.0;
  p.mutate_weights_severe_prob = 0.0;
  p.weight_mutation_rate = 1.0;  // every mutated child differs from its parent
  p.champion_min_species_size = min_species_size;
  p.champion_min_offspring = min_offspring;
  Population pop(p, 3, 1, 3);
  for (std::size_t i = 0; i < 5; ++i) pop.set_fitness(i, 1.0 + static_cast<double>(i));
  const Genome champion = pop.genomes()[4];
  pop.epoch();
  return std::find(pop.genomes().begin(), pop.genomes().end(), champion) != pop.genomes().end();
}

}  // namespace

TEST_CASE("neat 2002: only species of champion_min_species_size keep their champion") {
  for (int min_size : {1, 6}) REQUIRE(champion_survives_epoch(min_size, 0) == (min_size == 1));
}

TEST_CASE("neat 2002: only species given champion_min_offspring offspring keep their champion") {
  for (int min_offspring : {0, 5, 6}) {
    REQUIRE(champion_survives_epoch(0, min_offspring) == (min_offspring <= 5));
  }
}

namespace {

/// The links add-link adds to 200 genomes (seeds first..first+199) of 3 inputs, 2 outputs and
/// one hidden neuron (feed-forward pairs still free: output -> output only): each with its own
/// database, or all with `shared`.
std::vector<LinkGene> links_added(const NeatParameters& p, InnovationDatabase* shared,
                                  std::uint64_t first = 1) {
  std::vector<LinkGene> added;
  for (std::uint64_t seed = first; seed < first + 200; ++seed) {
    InnovationDatabase own(5);
    InnovationDatabase& db = shared ? *shared : own;
    Rng rng(seed);
    Genome g = Genome::minimal(3, 2, p, db, rng);
    g.add_hidden_layer(1, p, db, rng);
    const std::size_t before = g.links().size();
    g.mutate_add_link(p, db, rng);
    if (g.links().size() > before) added.push_back(g.links().back());
  }
  return added;
}

/// links_added with recurrent links off, one database per genome.
std::vector<LinkGene> added_links(bool output_links_recurrent, double new_link_weight_range) {
  NeatParameters p;
  p.recurrent_prob = 0.0;
  p.output_links_recurrent = output_links_recurrent;
  p.weight_replacement_max_power = 4.0;
  p.max_weight = 8.0;
  p.new_link_weight_range = new_link_weight_range;
  return links_added(p, nullptr);
}

}  // namespace

TEST_CASE("neat 2002: output_links_recurrent keeps feed-forward new links off the outputs") {
  const std::vector<LinkGene> multineat = added_links(false, 0.0);
  REQUIRE(multineat.size() > 50);  // output -> output links
  for (const LinkGene& l : multineat) REQUIRE(l.from >= 3);
  REQUIRE(added_links(true, 0.0).empty());
}

TEST_CASE("neat 2002: new_link_weight_range sets the range of a new link's weight") {
  double widest = 0.0;
  for (const LinkGene& l : added_links(false, 0.0)) widest = std::max(widest, std::fabs(l.weight));
  REQUIRE(widest > 1.0);  // weight_replacement_max_power 4
  for (const LinkGene& l : added_links(false, 1.0)) REQUIRE(std::fabs(l.weight) <= 1.0);
}

TEST_CASE("neat 2002: initial topologies hidden_layer and random") {
  NeatParameters p;
  p.population_size = 30;
  p.initial_topology = InitialTopology::hidden_layer;
  p.initial_hidden_neurons = 4;
  const Population layer(p, 3, 2, 1);
  for (const Genome& g : layer.genomes()) {
    REQUIRE(g.num_hidden() == 4);
    REQUIRE(g.num_links() == 3 * 2 + 4 * (3 + 2));
    REQUIRE_NOTHROW(g.check());
    REQUIRE(g.links().back().innovation == layer.genomes()[0].links().back().innovation);
  }
  p.initial_topology = InitialTopology::random;
  const Population random(p, 3, 2, 1);
  std::set<int> sizes;
  for (const Genome& g : random.genomes()) {
    REQUIRE(g.num_hidden() >= 1);
    REQUIRE(g.num_hidden() <= 4);
    REQUIRE_NOTHROW(g.check());
    sizes.insert(g.num_hidden());
  }
  REQUIRE(sizes.size() >= 3);
}

TEST_CASE("neat 2002: the code profile changes the mechanisms only, never the paper's values") {
  for (bool large : {false, true}) {
    const nlohmann::json text = bench::neat_2002_parameters(large).to_json();
    const nlohmann::json code = bench::neat_2002_code_parameters(large).to_json();
    std::set<std::string> changed;
    for (const auto& [key, value] : text.items()) {
      if (code.at(key) != value) changed.insert(key);
    }
    REQUIRE(changed == std::set<std::string>{"champion_min_offspring",
                                             "champion_min_species_size",
                                             "innovations_forever",
                                             "mate_draws",
                                             "multipoint_crossover_rate",
                                             "mutate_weights_severe_prob",
                                             "mutation_scheme",
                                             "new_link_weight_range",
                                             "offspring_fraction_carry",
                                             "output_links_recurrent",
                                             "parallel_recurrent_links",
                                             "stagnant_species",
                                             "stagnation_penalty",
                                             "stagnation_spares_best",
                                             "survival_rate",
                                             "weight_mutation_neat_code"});
    REQUIRE_NOTHROW(bench::neat_2002_code_parameters(large).validate());
  }
}

TEST_CASE("neat 2002: the profile and the ablations") {
  const NeatParameters small = bench::neat_2002_parameters(false);
  const NeatParameters large = bench::neat_2002_parameters(true);
  REQUIRE(small.population_size == 150);
  REQUIRE(large.population_size == 1000);
  REQUIRE(small.weight_diff_coeff == 0.4);
  REQUIRE(large.weight_diff_coeff == 3.0);
  REQUIRE(large.compat_threshold == 4.0);
  REQUIRE(small.mutate_add_link_prob == 0.05);
  REQUIRE(large.mutate_add_link_prob == 0.3);
  REQUIRE_NOTHROW(small.validate());
  REQUIRE(bench::ablate(small, "mating").crossover_rate == 0.0);
  const NeatParameters one_species = bench::ablate(small, "speciation");
  REQUIRE(one_species.compat_threshold > 1e100);
  REQUIRE(one_species.initial_topology == InitialTopology::random);  // NEAT 2002, 5.5
  const NeatParameters fixed = bench::ablate(small, "growth");
  REQUIRE(fixed.mutate_add_neuron_prob == 0.0);
  REQUIRE(fixed.mutate_add_link_prob == 0.0);
  REQUIRE(fixed.initial_topology == InitialTopology::hidden_layer);
  REQUIRE(bench::ablate(small, "initial-topology").initial_topology == InitialTopology::random);
  REQUIRE_THROWS_AS(bench::ablate(small, "elitism"), std::invalid_argument);
  // Without speciation a run has one species throughout.
  Population pop(bench::ablate(small, "speciation"), 7, 1, 2);
  for (int g = 0; g < 3; ++g) {
    for (std::size_t i = 0; i < pop.genomes().size(); ++i) pop.set_fitness(i, 1.0 + i % 7);
    pop.epoch();
    REQUIRE(pop.species_count() == 1);
  }
}

namespace {

/// How often add-neuron split each link of a minimal 3-input genome (two inputs and the bias
/// into one output), over 2,000 independent mutations; key -1 counts the failed ones.
std::map<int, int> split_counts(int split_oldest_below) {
  NeatParameters p;
  p.split_bias_links = false;
  p.erase_split_link = false;
  p.split_oldest_below = split_oldest_below;
  std::map<int, int> counts;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    InnovationDatabase db(4);
    Rng rng(seed);
    Genome g = Genome::minimal(3, 1, p, db, rng);
    if (!g.mutate_add_neuron(p, db, rng)) ++counts[-1];
    for (const LinkGene& l : g.links()) {
      if (!l.enabled) ++counts[l.from];
    }
  }
  return counts;
}

}  // namespace

TEST_CASE("neat 2002: split_oldest_below makes small genomes split their oldest link") {
  // Inputs 0 and 1, bias 2: the bias link is never split; input 0's link is the oldest.
  const std::map<int, int> uniform = split_counts(0);
  const std::map<int, int> oldest = split_counts(15);
  REQUIRE(uniform.count(2) == 0);
  REQUIRE(oldest.count(2) == 0);
  // Uniform: about half each, never failing. Oldest first: 0.7 for the first link, 0.3 x 0.7
  // for the second, and no split when the walk passes both (0.09), as in NEAT's code.
  REQUIRE(uniform.count(-1) == 0);
  REQUIRE(std::abs(uniform.at(0) / 2000.0 - 0.5) < 0.05);
  REQUIRE(std::abs(oldest.at(0) / 2000.0 - 0.7) < 0.05);
  REQUIRE(std::abs(oldest.at(1) / 2000.0 - 0.21) < 0.05);
  REQUIRE(std::abs(oldest.at(-1) / 2000.0 - 0.09) < 0.03);
  // Genomes of 15 links or more choose uniformly again.
  REQUIRE(split_counts(3) == uniform);
}

namespace {

/// A population of many species (weights alone tell them apart) whose structure grows.
NeatParameters many_species(int stagnation_age) {
  NeatParameters p;
  p.population_size = 60;
  p.dynamic_compatibility = false;
  p.compat_threshold = 0.5;
  p.weight_diff_coeff = 3.0;
  p.mutation_scheme = MutationScheme::independent;
  p.mutate_add_neuron_prob = 0.5;
  p.mutate_add_link_prob = 0.5;
  p.mutate_weights_prob = 1.0;
  p.population_stagnation_age = stagnation_age;
  return p;
}

/// Distinct sets of neuron ids among the genomes.
std::size_t structures(const Population& pop) {
  std::set<std::vector<int>> seen;
  for (const Genome& g : pop.genomes()) {
    std::vector<int> ids;
    for (const NeuronGene& n : g.neurons()) ids.push_back(n.id);
    seen.insert(ids);
  }
  return seen.size();
}

}  // namespace

TEST_CASE("neat 2002: population_stagnation_age gives every offspring to the two best champions") {
  for (int age : {0, 3}) {
    Population pop(many_species(age), 3, 1, 11);
    // The best never rises after generation 0, so the fourth epoch finds 3 stagnant generations.
    for (int generation = 0; generation < 4; ++generation) {
      for (std::size_t i = 0; i < pop.genomes().size(); ++i) pop.set_fitness(i, 1.0);
      pop.epoch();
    }
    INFO("population_stagnation_age " << age);
    if (age == 0) {
      REQUIRE(structures(pop) > 2);
    } else {
      // Children of two champions by weight changes or one new link: two neuron sets at most.
      REQUIRE(structures(pop) <= 2);
    }
  }
}

TEST_CASE("neat 2002: population_stagnation_age is saved in the checkpoint") {
  Population pop(many_species(5), 3, 1, 2);
  for (int generation = 0; generation < 3; ++generation) {
    for (std::size_t i = 0; i < pop.genomes().size(); ++i) pop.set_fitness(i, 1.0);
    pop.epoch();
  }
  Population copy = Population::restore(pop.checkpoint());
  // Stagnant generations 1 and 2 came before the restore; the sixth epoch finds 5.
  for (int generation = 0; generation < 3; ++generation) {
    for (std::size_t i = 0; i < pop.genomes().size(); ++i) {
      pop.set_fitness(i, 1.0);
      copy.set_fitness(i, 1.0);
    }
    pop.epoch();
    copy.epoch();
  }
  REQUIRE(copy.checkpoint() == pop.checkpoint());
  REQUIRE(structures(pop) <= 2);  // the stagnation came after the restore
}

TEST_CASE("neat 2002: the species champion test moves on to species not yet tested") {
  NeatParameters p = many_species(0);
  p.mutate_add_neuron_prob = p.mutate_add_link_prob = 0.0;
  Population pop(p, 3, 1, 5);
  REQUIRE(pop.species().size() > 3);
  for (std::size_t i = 0; i < pop.genomes().size(); ++i) {
    pop.set_fitness(i, 1.0 + static_cast<double>(i));
  }
  std::map<int, bool> checked;
  const std::size_t best = bench::genome_to_test(pop, bench::ChampionTest::best, checked);
  REQUIRE(best == pop.genomes().size() - 1);
  REQUIRE(bench::genome_to_test(pop, bench::ChampionTest::species, checked) == best);
  auto species_of = [&](std::size_t index) {
    for (const Species& s : pop.species()) {
      if (std::find(s.members.begin(), s.members.end(), index) != s.members.end()) return s.id;
    }
    return -1;
  };
  const int tested = species_of(best);
  pop.epoch();
  // Nothing improves now: the tested species stays checked, the test moves to another one.
  for (std::size_t i = 0; i < pop.genomes().size(); ++i) pop.set_fitness(i, 0.5);
  std::set<int> seen = {tested};
  for (int k = 0; k < 3; ++k) {
    const std::size_t next = bench::genome_to_test(pop, bench::ChampionTest::species, checked);
    REQUIRE(seen.insert(species_of(next)).second);
  }
  REQUIRE(bench::genome_to_test(pop, bench::ChampionTest::best, checked) == 0);
}

namespace {

/// The weights each (from, to) pair got, pair by pair.
std::map<std::pair<int, int>, std::set<double>> weights_by_pair(const std::vector<LinkGene>& ls) {
  std::map<std::pair<int, int>, std::set<double>> out;
  for (const LinkGene& l : ls) out[{l.from, l.to}].insert(l.weight);
  return out;
}

/// A genome from JSON text: the bias, 1 output, one link of the given weight and mutation_num.
Genome one_link(double weight, const char* mutation_num) {
  std::string link = R"({"innovation":0,"from":0,"to":1,"weight":)" + std::to_string(weight);
  if (mutation_num) link += std::string(R"(,"mutation_num":)") + mutation_num;
  return Genome::from_json(nlohmann::json::parse(
      R"({"format":"morphodev-genome","version":1,"neurons":[{"id":0,"type":"bias"},)"
      R"({"id":1,"type":"output"}],"links":[)" +
      link + "}]}"));
}

}  // namespace

TEST_CASE("neat 2002: new_link_weight_shared gives a generation's same new link one weight") {
  NeatParameters p;
  p.recurrent_prob = 0.0;
  p.weight_replacement_max_power = 4.0;
  p.max_weight = 8.0;
  InnovationDatabase db(5);
  const auto drawn = weights_by_pair(links_added(p, &db));
  REQUIRE(
      std::any_of(drawn.begin(), drawn.end(), [](const auto& e) { return e.second.size() > 1; }));

  p.new_link_weight_shared = true;
  InnovationDatabase shared_db(5);
  const std::vector<LinkGene> first = links_added(p, &shared_db);
  REQUIRE(first.size() > 50);
  const auto shared = weights_by_pair(first);
  for (const auto& [pair, weights] : shared) REQUIRE(weights.size() == 1);
  for (const LinkGene& l : first) REQUIRE_FALSE(l.mutation_num);  // compatibility_mutation_num off

  shared_db.start_generation();  // the next generation draws anew
  const auto next = weights_by_pair(links_added(p, &shared_db, 201));
  REQUIRE(next.size() == shared.size());
  for (const auto& [pair, weights] : next) {
    REQUIRE(weights.size() == 1);
    REQUIRE(*weights.begin() != *shared.at(pair).begin());
  }
}

TEST_CASE("neat 2002: with compatibility_mutation_num a shared weight counts as 0") {
  NeatParameters p;
  p.recurrent_prob = 0.0;
  p.new_link_weight_shared = true;
  p.compatibility_mutation_num = true;
  InnovationDatabase db(5);
  std::map<std::pair<int, int>, int> seen;
  for (const LinkGene& l : links_added(p, &db)) {
    const bool repeat = seen[{l.from, l.to}]++ > 0;
    REQUIRE(l.mutation_num.has_value() == repeat);
    if (repeat) REQUIRE(*l.mutation_num == 0.0);
  }
}

TEST_CASE(
    "neat 2002: compatibility_mutation_num compares the weights of the last weight mutation") {
  NeatParameters p;
  p.excess_coeff = p.disjoint_coeff = 0.0;
  p.weight_diff_coeff = 1.0;
  p.bias_diff_coeff = 0.0;
  const Genome a = one_link(1.0, "0");
  const Genome b = one_link(3.0, "0");
  const Genome c = one_link(3.0, nullptr);
  REQUIRE(a.distance(b, p) == 2.0);
  p.compatibility_mutation_num = true;
  REQUIRE(a.distance(b, p) == 0.0);
  REQUIRE(a.distance(c, p) == 3.0);  // c compares its weight, a its mutation_num 0
  Genome mutated = b;
  Rng rng(4);
  mutated.mutate_weights(p, rng);
  REQUIRE_FALSE(mutated.links()[0].mutation_num);
  REQUIRE(a.distance(mutated, p) == std::fabs(mutated.links()[0].weight));
}

TEST_CASE("neat 2002: compatibility_mutation_num marks add-neuron's two links") {
  for (bool on : {false, true}) {
    NeatParameters p;
    p.compatibility_mutation_num = on;
    p.split_bias_links = true;
    InnovationDatabase db(3);
    Rng rng(3);
    Genome g = Genome::minimal(2, 1, p, db, rng);
    REQUIRE(g.mutate_add_neuron(p, db, rng));
    int marked = 0;
    for (const LinkGene& l : g.links()) {
      if (l.mutation_num) {
        REQUIRE(*l.mutation_num == 0.0);
        ++marked;
      }
    }
    REQUIRE(marked == (on ? 2 : 0));
  }
}

TEST_CASE("neat 2002: mutation_num survives JSON and crossover, and is absent by default") {
  const Genome a = one_link(1.5, "0.25");
  REQUIRE(Genome::from_json(a.to_json()) == a);
  REQUIRE(a.to_json()["links"][0]["mutation_num"] == 0.25);
  REQUIRE_FALSE(one_link(1.5, nullptr).to_json()["links"][0].contains("mutation_num"));
  REQUIRE_THROWS_AS(one_link(1.5, "\"x\""), morphodev::InputError);
  NeatParameters p;
  Rng rng(1);
  const Genome b = one_link(2.5, nullptr);
  const Genome average = Genome::crossover(a, 1.0, b, 0.5, false, p, rng);
  REQUIRE(average.links()[0].weight == 2.0);
  REQUIRE(*average.links()[0].mutation_num == 0.5 * (0.25 + 2.5));
}

TEST_CASE("neat 2002: a run with shared link weights and mutation_num resumes bit-identically") {
  NeatParameters p = many_species(0);
  p.mutation_scheme = MutationScheme::neat;  // a structural child keeps its marks
  p.new_link_weight_shared = true;
  p.compatibility_mutation_num = true;
  p.innovations_forever = false;
  Population pop(p, 3, 1, 9);
  auto evaluate = [](Population& q) {
    for (std::size_t i = 0; i < q.genomes().size(); ++i) {
      q.set_fitness(i, 1.0 + 0.01 * static_cast<double>(q.genomes()[i].num_links()));
    }
  };
  bool marked = false;
  for (int generation = 0; generation < 4; ++generation) {
    evaluate(pop);
    pop.epoch();
  }
  Population copy = Population::restore(nlohmann::json::parse(pop.checkpoint().dump()));
  for (int generation = 0; generation < 4; ++generation) {
    evaluate(pop);
    evaluate(copy);
    pop.epoch();
    copy.epoch();
    for (const Genome& g : pop.genomes()) {
      for (const LinkGene& l : g.links()) marked = marked || l.mutation_num.has_value();
    }
  }
  REQUIRE(marked);
  REQUIRE(copy.checkpoint() == pop.checkpoint());
}

TEST_CASE("neat 2002: offspring counts carry the fractions as Stanley's code does") {
  // Four species expecting 0.75 each of 3: the carry passes 1 at the second and third; the
  // fourth leaves it at exactly 1, so the total is 2 and the last of the largest gets one more.
  REQUIRE(carried_offspring_counts({{0.75}, {0.75}, {0.75}, {0.75}}, 3) ==
          std::vector<int>{0, 1, 2, 0});
  // Whole parts stay with their species, an empty species gets nothing, and the carry (0.5 +
  // 0.25 + 0.25, never above 1) leaves one offspring short: it goes to the first species, with 2.
  REQUIRE(carried_offspring_counts({{2.5, 0.25}, {}, {1.25}}, 4) == std::vector<int>{3, 0, 1});
  // Short by more than one: every offspring to the species expecting the most.
  REQUIRE(carried_offspring_counts({{0.5}, {1.0}}, 4) == std::vector<int>{0, 4});
}

TEST_CASE("neat 2002: offspring_fraction_carry keeps the population size") {
  NeatParameters p = many_species(0);
  p.offspring_fraction_carry = true;
  Population pop(p, 3, 1, 4);
  for (int generation = 0; generation < 5; ++generation) {
    for (std::size_t i = 0; i < pop.genomes().size(); ++i) {
      pop.set_fitness(i, 1.0 + static_cast<double>((i * 7) % 11));
    }
    pop.epoch();
    REQUIRE(pop.genomes().size() == 60);
    REQUIRE(pop.species_count() > 3);
  }
}

namespace {

/// Add-link on minimal genomes of 2 inputs, the bias and 1 output (every feed-forward pair
/// taken), 200 seeds, one database, recurrent links only and never self-loops.
std::vector<Genome> recurrent_link_added(bool parallel, InnovationDatabase& db) {
  NeatParameters p;
  p.recurrent_prob = 1.0;
  p.recurrent_loop_prob = 0.0;
  p.output_links_recurrent = true;
  p.parallel_recurrent_links = parallel;
  std::vector<Genome> out;
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    Rng rng(seed);
    Genome g = Genome::minimal(3, 1, p, db, rng);
    if (g.mutate_add_link(p, db, rng)) out.push_back(g);
  }
  return out;
}

}  // namespace

TEST_CASE("neat 2002: parallel_recurrent_links adds a recurrent link beside a feed-forward one") {
  InnovationDatabase plain(5);
  REQUIRE(recurrent_link_added(false, plain).empty());

  InnovationDatabase db(5);
  const std::vector<Genome> added = recurrent_link_added(true, db);
  REQUIRE(added.size() > 150);
  std::map<std::pair<int, int>, int> innovation_of;
  for (const Genome& g : added) {
    const LinkGene& l = g.links().back();
    REQUIRE(l.recurrent);
    REQUIRE(g.has_link(l.from, l.to, false));  // the feed-forward link of the same pair
    for (const LinkGene& other : g.links()) {
      if (&other != &l) REQUIRE(other.innovation != l.innovation);
    }
    const auto [it, first] = innovation_of.emplace(std::make_pair(l.from, l.to), l.innovation);
    REQUIRE(it->second == l.innovation);  // the same parallel link, the same number
    REQUIRE_NOTHROW(g.check());
    REQUIRE(Genome::from_json(g.to_json()) == g);
  }
  REQUIRE(innovation_of.size() == 3);  // from each input and the bias
  REQUIRE(InnovationDatabase::from_json(db.to_json()) == db);
  REQUIRE_FALSE(InnovationDatabase::from_json(db.to_json()) == InnovationDatabase(5));
}

TEST_CASE("neat 2002: a parallel link adds its weight to the other's in the network") {
  InnovationDatabase db(5);
  const Genome g = recurrent_link_added(true, db).front();
  const LinkGene& extra = g.links().back();
  nlohmann::json merged = g.to_json();
  merged["links"].erase(merged["links"].size() - 1);
  for (auto& l : merged["links"]) {
    if (l["from"] == extra.from && l["to"] == extra.to) {
      l["weight"] = l["weight"].get<double>() + extra.weight;
    }
  }
  Network a(g);
  Network b(Genome::from_json(merged));
  const double in[3] = {0.3, -0.7, 1.0};  // the bias last
  a.set_inputs(in, 3);
  b.set_inputs(in, 3);
  a.activate();
  b.activate();
  REQUIRE(a.outputs()[0] == Approx(b.outputs()[0]).epsilon(1e-12));
  REQUIRE(a.outputs()[0] != 0.5);
}

TEST_CASE("neat 2002: a genome with two links of one pair and one recurrent flag is refused") {
  nlohmann::json j = nlohmann::json::parse(
      R"({"format":"morphodev-genome","version":1,"neurons":[{"id":0,"type":"bias"},)"
      R"({"id":1,"type":"output"}],"links":[{"innovation":0,"from":0,"to":1,"weight":0.5},)"
      R"({"innovation":3,"from":0,"to":1,"weight":0.25,"recurrent":true}]})");
  REQUIRE_NOTHROW(Genome::from_json(j));
  j["links"][1]["recurrent"] = false;
  try {
    Genome::from_json(j, "g.json");
    FAIL("accepted");
  } catch (const morphodev::InputError& e) {
    REQUIRE_THAT(e.what(), Catch::Contains("g.json") &&
                               Catch::Contains("links 0 and 3 join the same neurons with the same "
                                               "recurrent flag"));
  }
}

TEST_CASE("neat 2002: parallel_recurrent_links keeps genomes valid through splits and matings") {
  for (bool forever : {true, false}) {
    NeatParameters p;
    p.population_size = 60;
    p.recurrent_prob = 0.5;
    p.recurrent_loop_prob = 0.2;
    p.output_links_recurrent = true;
    p.parallel_recurrent_links = true;
    p.mutate_add_link_prob = 0.5;
    p.mutate_add_neuron_prob = 0.3;
    p.innovations_forever = forever;
    Population pop(p, 4, 1, 7);
    Rng fitness(11);
    int parallel = 0;
    for (int generation = 0; generation < 40; ++generation) {
      for (std::size_t i = 0; i < pop.genomes().size(); ++i) pop.set_fitness(i, fitness.uniform());
      REQUIRE_NOTHROW(pop.epoch());
      for (const Genome& g : pop.genomes()) {
        REQUIRE_NOTHROW(g.check());
        for (const LinkGene& l : g.links()) parallel += g.has_link(l.from, l.to, !l.recurrent);
      }
    }
    REQUIRE(parallel > 0);
  }
}

TEST_CASE("neat 2002: add-link never gives a genome an innovation number it already has") {
  NeatParameters p;
  p.recurrent_prob = 0.0;
  p.parallel_recurrent_links = true;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    InnovationDatabase db(5);
    Rng rng(seed);
    Genome g = Genome::minimal(3, 2, p, db, rng);
    g.add_hidden_layer(1, p, db, rng);
    // An input -> hidden link flagged recurrent under its feed-forward number (as a genome
    // read from a file may be): a new feed-forward link of that pair would repeat the number.
    nlohmann::json j = g.to_json();
    for (auto& l : j["links"]) {
      if (l["to"] == 5 && l["from"] == 0) l["recurrent"] = true;
    }
    g = Genome::from_json(j);
    const std::size_t before = g.links().size();
    REQUIRE_NOTHROW(g.mutate_add_link(p, db, rng));
    REQUIRE(g.links().size() <= before + 1);
    REQUIRE_NOTHROW(g.check());
  }
}

TEST_CASE("neat 2002: a bad recurrent_links record names its pointer") {
  InnovationDatabase db(5);
  recurrent_link_added(true, db);
  const nlohmann::json good = db.to_json();
  REQUIRE(good.contains("recurrent_links"));
  REQUIRE_FALSE(InnovationDatabase(5).to_json().contains("recurrent_links"));
  auto problem = [](const nlohmann::json& j) {
    try {
      InnovationDatabase::from_json(j, "c.json", "/population/innovations");
    } catch (const morphodev::InputError& e) {
      return e.problems()[0].pointer + ": " + e.problems()[0].message;
    }
    return std::string("<no error>");
  };
  nlohmann::json j = good;
  j["recurrent_links"][0] = {1, 4};
  REQUIRE(problem(j) ==
          "/population/innovations/recurrent_links/0: expected [from, to, innovation]");
  j = good;
  j["recurrent_links"][0][2] = good["next_innovation"];
  REQUIRE(problem(j) == "/population/innovations/recurrent_links/0/2: expected an innovation "
                        "below next_innovation");
}
