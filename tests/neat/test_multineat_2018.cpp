// Each behaviour of the study's MultiNEAT (2018-03 to 2019-02) as a parameter, against the
// alternative morphodev offers (docs/neat.md lists them).

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "morphodev/neat/genome.hpp"
#include "morphodev/neat/innovation_database.hpp"
#include "morphodev/neat/network.hpp"
#include "morphodev/neat/population.hpp"
#include "morphodev/neat/rng.hpp"

using namespace morphodev::neat;

namespace {

/// Offspring are exact copies of their one parent: no crossover, and the only mutation is a
/// severe weight mutation that (MultiNEAT 2018) stores nothing.
NeatParameters cloning(int population) {
  NeatParameters p;
  p.population_size = population;
  p.crossover_rate = 0.0;
  p.mutate_add_link_prob = p.mutate_add_neuron_prob = p.mutate_rem_link_prob = 0.0;
  p.mutate_neuron_biases_prob = 0.0;
  p.mutate_weights_prob = 1.0;
  p.mutate_weights_severe_prob = 1.0;
  p.severe_weight_mutation = SevereWeightMutation::noop;
  return p;
}

/// Indices (into the previous generation) of the genomes the new generation copies.
std::set<std::size_t> parents(const std::vector<Genome>& before, const Population& pop) {
  std::set<std::size_t> found;
  for (const Genome& g : pop.genomes()) {
    auto it = std::find(before.begin(), before.end(), g);
    REQUIRE(it != before.end());
    found.insert(static_cast<std::size_t>(it - before.begin()));
  }
  return found;
}

/// One species of 40, fitness 1 + index, one epoch: the genomes that became parents.
std::set<std::size_t> parents_in_one_species(ParentSelection selection) {
  NeatParameters p = cloning(40);
  p.dynamic_compatibility = false;
  p.compat_threshold = 1e9;
  p.survival_rate = 0.1;
  p.parent_selection = selection;
  p.tournament_size = 1;
  Population pop(p, 3, 1, 21);
  REQUIRE(pop.species_count() == 1);
  for (std::size_t i = 0; i < 40; ++i) pop.set_fitness(i, 1.0 + static_cast<double>(i));
  const std::vector<Genome> before = pop.genomes();
  pop.epoch();
  return parents(before, pop);
}

/// The parent of every genome of the next generation comes from these species (previous ids).
std::set<int> parent_species(double best_fitness, double other_fitness, NonpositiveFitness mode) {
  NeatParameters p = cloning(40);
  p.dynamic_compatibility = false;
  p.compat_threshold = 0.3;  // many species
  p.nonpositive_fitness = mode;
  Population pop(p, 3, 1, 5);
  REQUIRE(pop.species_count() >= 3);
  const int best_species = pop.species().front().id;  // genome 0 founded the first species
  std::vector<int> species_of(40);
  for (const Species& s : pop.species()) {
    for (std::size_t m : s.members) {
      species_of[m] = s.id;
      pop.set_fitness(m, s.id == best_species ? best_fitness : other_fitness);
    }
  }
  const std::vector<Genome> before = pop.genomes();
  pop.epoch();
  std::set<int> result;
  for (std::size_t i : parents(before, pop)) result.insert(species_of[i]);
  return result;
}

Genome grown(const NeatParameters& p, InnovationDatabase& db, Rng& rng, std::size_t links) {
  Genome g = Genome::minimal(3, 2, p, db, rng);
  while (g.links().size() < links) REQUIRE(g.mutate_add_neuron(p, db, rng));
  return g;
}

}  // namespace

TEST_CASE("multineat 2018: parent_selection uniform, tournament and roulette pools") {
  // 40 members, survival 0.1. MultiNEAT: uniform among floor(4) + 1 = 5; tournament of 1
  // among ceil(4) = 4; roulette among those 4 by fitness above the 4th's, so 3.
  const std::set<std::size_t> top5 = {35, 36, 37, 38, 39};
  const std::set<std::size_t> top4 = {36, 37, 38, 39};
  const std::set<std::size_t> top3 = {37, 38, 39};
  REQUIRE(parents_in_one_species(ParentSelection::uniform) == top5);
  REQUIRE(parents_in_one_species(ParentSelection::tournament) == top4);
  REQUIRE(parents_in_one_species(ParentSelection::roulette) == top3);
}

TEST_CASE("multineat 2018: neuron_bias_in_activation") {
  Genome g;
  g.add_neuron({0, NeuronType::input, 0.0, Activation::linear, 1.0});
  g.add_neuron({1, NeuronType::bias, 0.0, Activation::linear, 1.0});
  g.add_neuron({2, NeuronType::output, 0.75, Activation::unsigned_sigmoid, 1.0});
  g.add_link({0, 0, 2, 2.0, true, false, {}});
  const double in[2] = {0.5, 1.0};
  Network with(g, true), without(g, false);
  with.set_inputs(in, 2);
  without.set_inputs(in, 2);
  with.activate();
  without.activate();
  REQUIRE(with.outputs()[0] == Approx(1.0 / (1.0 + std::exp(-(1.0 + 0.75)))));
  REQUIRE(without.outputs()[0] == Approx(1.0 / (1.0 + std::exp(-1.0))));
  REQUIRE_FALSE(NeatParameters{}.neuron_bias_in_activation);
}

TEST_CASE("multineat 2018: normalize_genome_size divides excess and disjoint by the links") {
  NeatParameters p;
  p.weight_diff_coeff = p.bias_diff_coeff = 0.0;
  p.erase_split_link = false;
  InnovationDatabase db(5);
  Rng rng(3);
  const Genome a = Genome::minimal(3, 2, p, db, rng);
  Genome b = a;
  REQUIRE(b.mutate_add_neuron(p, db, rng));  // 2 excess genes, b has 8 link genes
  p.normalize_genome_size = false;
  REQUIRE(a.distance(b, p) == Approx(2.0));
  p.normalize_genome_size = true;
  REQUIRE(a.distance(b, p) == Approx(2.0 / 8.0));
  REQUIRE(NeatParameters{}.normalize_genome_size);
}

TEST_CASE("multineat 2018: kill_worst_species_each acts only with kill_worst_species") {
  auto run = [](bool kill, int each) {
    NeatParameters p;
    p.population_size = 40;
    p.dynamic_compatibility = false;
    p.compat_threshold = 0.5;
    p.kill_worst_species = kill;
    p.kill_worst_species_each = each;
    p.kill_worst_age = 0;
    Population pop(p, 3, 1, 6);
    std::vector<std::vector<Genome>> history;
    for (int g = 0; g < 6; ++g) {
      for (std::size_t i = 0; i < pop.genomes().size(); ++i) {
        pop.set_fitness(i, 1.0 + pop.genomes()[i].links()[0].weight);
      }
      pop.epoch();
      history.push_back(pop.genomes());
    }
    return history;
  };
  REQUIRE(run(false, 1) == run(false, 0));  // as in the study's MultiNEAT: read by nothing
  REQUIRE(run(true, 1) != run(true, 0));
}

TEST_CASE("multineat 2018: weights of the newest 20 % of links are replaced, others perturbed") {
  NeatParameters p;
  p.mutate_weights_severe_prob = 0.0;
  p.weight_mutation_rate = 1.0;
  p.weight_replacement_rate = 0.0;
  p.weight_mutation_max_power = 1e-6;
  p.weight_replacement_max_power = 5.0;
  InnovationDatabase db(5);
  Rng rng(4);
  const Genome before = grown(p, db, rng, 16);  // started with 6 links
  Genome g = before;
  REQUIRE(g.mutate_weights(p, rng));
  const std::size_t newest = 12;  // max(6, floor(0.8 * 16))
  for (std::size_t i = 0; i < 16; ++i) {
    const double change = std::fabs(g.links()[i].weight - before.links()[i].weight);
    if (i >= newest) {
      REQUIRE(change > 1e-5);
    } else {
      REQUIRE(change <= 1e-6);
    }
  }
  p.weight_replace_newest_fraction = 0.0;  // now nothing is replaced ...
  g = before;
  g.mutate_weights(p, rng);
  for (std::size_t i = 0; i < 16; ++i) {
    REQUIRE(std::fabs(g.links()[i].weight - before.links()[i].weight) <= 1e-6);
  }
  p.weight_replacement_rate = 1.0;  // ... or, at WeightReplacementRate 1, everything
  g = before;
  g.mutate_weights(p, rng);
  for (std::size_t i = 0; i < 16; ++i) {
    REQUIRE(std::fabs(g.links()[i].weight - before.links()[i].weight) > 1e-5);
  }
  // A genome with only its initial links has no newest links.
  Genome initial = Genome::minimal(3, 2, NeatParameters{}, db, rng);
  const Genome initial_before = initial;
  p.weight_replace_newest_fraction = 1.0;
  p.weight_replacement_rate = 0.0;
  initial.mutate_weights(p, rng);
  for (std::size_t i = 0; i < 6; ++i) {
    REQUIRE(std::fabs(initial.links()[i].weight - initial_before.links()[i].weight) <= 1e-6);
  }
}

TEST_CASE("multineat 2018: a severe weight mutation stores nothing, or replaces") {
  NeatParameters p;
  p.mutate_weights_severe_prob = 1.0;
  p.weight_mutation_rate = 1.0;
  InnovationDatabase db(5);
  Rng rng(5);
  const Genome before = Genome::minimal(3, 2, p, db, rng);
  Genome g = before;
  p.severe_weight_mutation = SevereWeightMutation::noop;
  REQUIRE(g.mutate_weights(p, rng));  // counts as a mutation, changes nothing
  REQUIRE(g == before);
  p.severe_weight_mutation = SevereWeightMutation::replace;
  p.weight_mutation_max_power = 0.0;
  REQUIRE(g.mutate_weights(p, rng));
  for (std::size_t i = 0; i < g.links().size(); ++i) {
    REQUIRE(g.links()[i].weight != before.links()[i].weight);
  }
}

TEST_CASE("multineat 2018: nonpositive_fitness floor counts fitness <= 0 as 1e-4") {
  // Every fitness negative: shifted by the minimum, only the best species has a share left;
  // floored, every species counts 1e-4 and gets offspring.
  const std::set<int> shifted = parent_species(-1.0, -3.0, NonpositiveFitness::shift);
  const std::set<int> floored = parent_species(-1.0, -3.0, NonpositiveFitness::floor);
  REQUIRE(shifted.size() == 1);
  REQUIRE(floored.size() >= 3);
}

TEST_CASE("multineat 2018: stagnant species penalized by 1e-7 or dropped") {
  auto run = [](StagnantSpecies mode, double fitness) {
    NeatParameters p = cloning(40);
    p.dynamic_compatibility = false;
    p.compat_threshold = 0.3;
    p.species_dropoff_age = 0;  // a generation without improvement is stagnation
    p.nonpositive_fitness = NonpositiveFitness::shift;
    p.stagnant_species = mode;
    Population pop(p, 3, 1, 5);
    for (std::size_t i = 0; i < 40; ++i) pop.set_fitness(i, fitness);
    pop.epoch();  // every species improves from -inf
    for (std::size_t i = 0; i < 40; ++i) pop.set_fitness(i, fitness);
    const std::vector<Genome> before = pop.genomes();
    const std::size_t species_before = pop.species_count();
    REQUIRE(species_before >= 3);
    pop.epoch();  // the species of generation 0 but genome 0's stagnate
    return parents(before, pop).size();
  };
  // With positive fitness a 1e-7 share rounds to no offspring, as dropping does ...
  REQUIRE(run(StagnantSpecies::penalize, 1.0) == run(StagnantSpecies::drop, 1.0));
  // ... but a penalized species still takes part: when every share is zero (all fitness equal
  // to the minimum), offspring go by species size, to it too; a dropped one gets none.
  REQUIRE(run(StagnantSpecies::penalize, 0.0) > run(StagnantSpecies::drop, 0.0));
}

TEST_CASE("neat code: stagnation_penalty and stagnation_spares_best") {
  // Parent genomes of the second epoch, when every species but the best is stagnant (and the
  // best too, since nothing improved, unless it is spared).
  auto run = [](double penalty, bool spares_best) {
    NeatParameters p = cloning(40);
    p.dynamic_compatibility = false;
    p.compat_threshold = 0.3;
    p.species_dropoff_age = 0;
    p.stagnation_penalty = penalty;
    p.stagnation_spares_best = spares_best;
    Population pop(p, 3, 1, 5);
    for (std::size_t i = 0; i < 40; ++i) pop.set_fitness(i, 1.0);
    pop.epoch();
    for (std::size_t i = 0; i < 40; ++i) pop.set_fitness(i, 1.0);
    const std::vector<Genome> before = pop.genomes();
    REQUIRE(pop.species_count() >= 3);
    pop.epoch();
    return parents(before, pop).size();
  };
  const std::size_t spared = run(1e-7, true);
  // Penalizing the best species too leaves every share in proportion: all species reproduce.
  REQUIRE(run(1e-7, false) > spared);
  REQUIRE(run(0.01, false) == run(1e-7, false));
  // A milder penalty gives the stagnant species some offspring beside the spared best.
  REQUIRE(run(0.5, true) > spared);
}

TEST_CASE("neat code: mate_draws 1 lets a genome mate with itself (a mutated copy)") {
  // One species of 40 with a small parent pool; every offspring by crossover, crossover children
  // unmutated, mutation a clone: a child equal to a previous genome was a self-mating.
  auto copies = [](int draws) {
    NeatParameters p = cloning(40);
    p.dynamic_compatibility = false;
    p.compat_threshold = 1e9;
    p.crossover_rate = 1.0;
    p.overall_mutation_rate = 0.0;
    p.survival_rate = 0.05;
    p.mate_draws = draws;
    Population pop(p, 6, 2, 5);
    for (std::size_t i = 0; i < 40; ++i) pop.set_fitness(i, 1.0 + static_cast<double>(i));
    const std::vector<Genome> before = pop.genomes();
    pop.epoch();
    int n = 0;
    for (const Genome& g : pop.genomes()) {
      n += std::find(before.begin(), before.end(), g) != before.end();
    }
    return n;
  };
  REQUIRE(copies(1) > copies(8) + 5);
}

TEST_CASE("neat code: toggle-enable keeps every neuron's last link, re-enable undoes it") {
  NeatParameters p;
  InnovationDatabase db(5);
  Rng rng(11);
  auto enabled = [](const Genome& g) {
    return std::count_if(g.links().begin(), g.links().end(),
                         [](const LinkGene& l) { return l.enabled; });
  };
  Genome single = Genome::minimal(3, 1, p, db, rng);  // one link out of each input
  for (int k = 0; k < 50; ++k) single.mutate_toggle_enable(rng);
  REQUIRE(enabled(single) == 3);
  Genome pair = Genome::minimal(3, 2, p, db, rng);  // two links out of each input
  pair.mutate_toggle_enable(rng);
  REQUIRE(enabled(pair) == 5);
  pair.mutate_reenable();
  REQUIRE(enabled(pair) == 6);
  for (int k = 0; k < 50; ++k) pair.mutate_toggle_enable(rng);
  REQUIRE(enabled(pair) >= 3);  // each input keeps one
  for (const int input : {0, 1, 2}) {
    REQUIRE(std::any_of(pair.links().begin(), pair.links().end(),
                        [&](const LinkGene& l) { return l.enabled && l.from == input; }));
  }
}

TEST_CASE("neat code: weight_mutation_neat_code perturbs, replaces or keeps each link") {
  NeatParameters p;
  p.weight_mutation_neat_code = true;
  p.weight_mutation_max_power = 1.0;
  p.max_weight = 1e9;
  // Fraction of mutations that leave a link unchanged, for the head and the tail (last 20 %) of
  // a 12-link genome; weights start at 100 so that a replacement (|w| <= 1) is recognisable.
  auto fractions = [&](double severe_prob) {
    p.mutate_weights_severe_prob = severe_prob;
    InnovationDatabase db(7);
    Rng rng(3);
    nlohmann::json j = Genome::minimal(6, 2, p, db, rng).to_json();
    REQUIRE(j["links"].size() == 12);
    for (auto& link : j["links"]) link["weight"] = 100.0;
    const Genome start = Genome::from_json(j);
    std::vector<int> kept(12, 0), replaced(12, 0);
    const int n = 4000;
    for (int k = 0; k < n; ++k) {
      Genome g = start;
      REQUIRE(g.mutate_weights(p, rng));
      for (std::size_t i = 0; i < 12; ++i) {
        kept[i] += g.links()[i].weight == 100.0;
        replaced[i] += std::fabs(g.links()[i].weight) <= 1.0;
      }
    }
    std::vector<double> out;  // head kept, head replaced, tail kept, tail replaced
    out.push_back((kept[0] + kept[9]) / (2.0 * n));
    out.push_back((replaced[0] + replaced[9]) / (2.0 * n));
    out.push_back((kept[10] + kept[11]) / (2.0 * n));
    out.push_back((replaced[10] + replaced[11]) / (2.0 * n));
    return out;
  };
  const std::vector<double> mild = fractions(0.0);
  REQUIRE(mild[0] == 0.0);
  REQUIRE(mild[1] == 0.0);
  REQUIRE(mild[2] == Approx(0.3).margin(0.03));
  REQUIRE(mild[3] == Approx(0.2).margin(0.03));
  const std::vector<double> severe = fractions(1.0);
  for (int tail : {0, 2}) {
    REQUIRE(severe[tail] == Approx(0.1).margin(0.02));
    REQUIRE(severe[tail + 1] == Approx(0.2).margin(0.03));
  }
}

TEST_CASE("multineat 2018: add-neuron never splits a bias link and erases the split link") {
  NeatParameters p;
  InnovationDatabase db(5);
  Rng rng(6);
  const Genome start = Genome::minimal(3, 2, p, db, rng);  // input 2 is the bias
  int bias_splits = 0;
  for (int k = 0; k < 60; ++k) {
    for (bool allowed : {false, true}) {
      p.split_bias_links = allowed;
      Genome g = start;
      REQUIRE(g.mutate_add_neuron(p, db, rng));
      const bool bias_split = !g.has_link(2, 3) || !g.has_link(2, 4);
      REQUIRE((allowed || !bias_split));
      bias_splits += bias_split;
    }
  }
  REQUIRE(bias_splits > 0);
  p.split_bias_links = false;
  p.erase_split_link = true;
  Genome erased = start;
  REQUIRE(erased.mutate_add_neuron(p, db, rng));
  REQUIRE(erased.links().size() == 7);
  REQUIRE(erased.num_links() == 7);
  REQUIRE_NOTHROW(erased.check());
  p.erase_split_link = false;
  Genome disabled = start;
  REQUIRE(disabled.mutate_add_neuron(p, db, rng));
  REQUIRE(disabled.links().size() == 8);
  REQUIRE(disabled.num_links() == 7);
}

TEST_CASE("multineat 2018: the dynamic threshold stops at min_compat_threshold 0.1") {
  REQUIRE(NeatParameters{}.min_compat_threshold == 0.1);
  for (double floor : {0.1, 0.2}) {
    NeatParameters p;
    p.population_size = 20;
    p.compat_threshold = 0.45;
    p.compat_threshold_modifier = 0.3;
    p.min_species = p.max_species = 1000;  // always too few species: lower the threshold
    p.min_compat_threshold = floor;
    Population pop(p, 3, 1, 7);
    for (int g = 0; g < 3; ++g) {
      for (std::size_t i = 0; i < 20; ++i) pop.set_fitness(i, 1.0);
      pop.epoch();
    }
    REQUIRE(pop.compat_threshold() == floor);
  }
}

TEST_CASE("multineat 2018: dynamic_compatibility false keeps the threshold") {
  // MultiNEAT 2018 tests every child against its species' copy of the parameters from the
  // species' founding: in effect a fixed threshold, which dynamic_compatibility false gives.
  for (bool dynamic : {false, true}) {
    NeatParameters p;
    p.population_size = 20;
    p.compat_threshold = 2.0;
    p.compat_threshold_modifier = 0.1;
    p.min_species = p.max_species = 1000;  // always too few species
    p.dynamic_compatibility = dynamic;
    Population pop(p, 3, 1, 7);
    for (int g = 0; g < 5; ++g) {
      for (std::size_t i = 0; i < 20; ++i) pop.set_fitness(i, 1.0 + 0.01 * i);
      pop.epoch();
    }
    if (dynamic) {
      REQUIRE(pop.compat_threshold() < 2.0);
    } else {
      REQUIRE(pop.compat_threshold() == 2.0);
    }
  }
}
