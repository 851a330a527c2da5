#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>

#include "morphodev/errors.hpp"
#include "morphodev/neat/network.hpp"
#include "morphodev/neat/population.hpp"

using namespace morphodev::neat;

namespace {

/// A deterministic fitness that rewards structure and a particular output: enough to make
/// species differ.
double toy_fitness(const Genome& g) {
  Network n(g);
  const double in[3] = {0.5, -0.5, 1.0};
  n.set_inputs(in, 3);
  n.settle();
  return 1.0 + n.outputs()[0] + 0.05 * g.num_hidden();
}

void evaluate(Population& pop) {
  for (std::size_t i = 0; i < pop.genomes().size(); ++i) {
    pop.set_fitness(i, toy_fitness(pop.genomes()[i]));
  }
}

NeatParameters small() {
  NeatParameters p;
  p.population_size = 40;
  return p;
}

}  // namespace

TEST_CASE("population: the initial generation is minimal and speciated") {
  Population pop(small(), 3, 1, 9);
  REQUIRE(pop.generation() == 0);
  REQUIRE(pop.genomes().size() == 40);
  std::size_t members = 0;
  for (const auto& s : pop.species()) members += s.members.size();
  REQUIRE(members == 40);
  for (const auto& g : pop.genomes()) {
    REQUIRE(g.num_hidden() == 0);
    REQUIRE(g.num_links() == 3);
  }
}

TEST_CASE("population: epoch requires every fitness and set_fitness checks its arguments") {
  Population pop(small(), 3, 1, 9);
  REQUIRE_THROWS_AS(pop.epoch(), std::logic_error);
  REQUIRE_THROWS_AS(pop.set_fitness(40, 1.0), std::out_of_range);
  REQUIRE_THROWS_AS(pop.set_fitness(0, std::nan("")), std::invalid_argument);
  NeatParameters bad = small();
  bad.population_size = 0;
  REQUIRE_THROWS_AS(Population(bad, 3, 1, 1), morphodev::InputError);
}

TEST_CASE("population: generations keep their size, valid genomes and shared innovations") {
  Population pop(small(), 3, 1, 4);
  for (int g = 0; g < 15; ++g) {
    evaluate(pop);
    const GenerationStats st = pop.epoch();
    REQUIRE(st.generation == g);
    REQUIRE(st.evaluations == 40LL * (g + 1));
    REQUIRE(st.q25 <= st.median);
    REQUIRE(st.median <= st.q75);
    REQUIRE(st.q75 <= st.best);
  }
  REQUIRE(pop.generation() == 15);
  std::map<std::pair<int, int>, int> innovation_of;
  for (const auto& g : pop.genomes()) {
    REQUIRE_NOTHROW(g.check());
    for (const auto& l : g.links()) {
      auto [it, fresh] = innovation_of.emplace(std::make_pair(l.from, l.to), l.innovation);
      REQUIRE(it->second == l.innovation);
    }
  }
  REQUIRE(pop.genomes().size() == 40);
}

TEST_CASE("population: the best individual survives unchanged (elitism) and best-ever is kept") {
  Population pop(small(), 3, 1, 5);
  for (int g = 0; g < 8; ++g) {
    evaluate(pop);
    std::size_t best = 0;
    for (std::size_t i = 1; i < pop.genomes().size(); ++i) {
      if (pop.fitness(i) > pop.fitness(best)) best = i;
    }
    const Genome champion = pop.genomes()[best];
    const double best_fitness = pop.fitness(best);
    pop.epoch();
    bool found = false;
    for (const auto& genome : pop.genomes()) found = found || genome == champion;
    REQUIRE(found);
    REQUIRE(pop.best_ever_fitness() >= best_fitness);
  }
}

TEST_CASE("population: the dynamic threshold moves against the species count") {
  NeatParameters p = small();
  p.min_species = 3;
  p.max_species = 5;
  p.compat_threshold = 0.3;  // start with far too many species
  p.compat_threshold_modifier = 1.0;
  Population pop(p, 3, 1, 2);
  int inside = 0;
  for (int g = 0; g < 60; ++g) {
    evaluate(pop);
    const double before = pop.compat_threshold();
    const int n = static_cast<int>(pop.species_count());
    pop.epoch();
    if (n > p.max_species) REQUIRE(pop.compat_threshold() > before);
    if (n < p.min_species && before > p.min_compat_threshold) {
      REQUIRE(pop.compat_threshold() < before);
    }
    if (n >= p.min_species && n <= p.max_species) REQUIRE(pop.compat_threshold() == before);
    if (g >= 30) inside += n >= p.min_species - 2 && n <= p.max_species + 2;
  }
  REQUIRE(pop.species_count() < 20);
  REQUIRE(inside >= 24);  // after settling (nearly) always within the bounds
}

TEST_CASE("population: the same seed gives the same run, another seed another run") {
  auto run = [](std::uint64_t seed) {
    Population pop(small(), 3, 1, seed);
    for (int g = 0; g < 6; ++g) {
      evaluate(pop);
      pop.epoch();
    }
    return pop.checkpoint().dump();
  };
  REQUIRE(run(17) == run(17));
  REQUIRE(run(17) != run(18));
}

TEST_CASE("population: fitness may be set in any order with identical results") {
  Population a(small(), 3, 1, 21), b(small(), 3, 1, 21);
  for (int g = 0; g < 4; ++g) {
    evaluate(a);
    for (std::size_t i = b.genomes().size(); i-- > 0;)
      b.set_fitness(i, toy_fitness(b.genomes()[i]));
    a.epoch();
    b.epoch();
  }
  REQUIRE(a.checkpoint() == b.checkpoint());
}

TEST_CASE("population: a restored checkpoint continues bit-identically") {
  Population pop(small(), 3, 1, 33);
  for (int g = 0; g < 5; ++g) {
    evaluate(pop);
    pop.epoch();
  }
  const std::string saved = pop.checkpoint().dump();  // through text, as on disk
  Population copy = Population::restore(nlohmann::json::parse(saved));
  REQUIRE(copy.checkpoint().dump() == saved);
  for (int g = 0; g < 4; ++g) {
    evaluate(pop);
    evaluate(copy);
    const GenerationStats a = pop.epoch();
    const GenerationStats b = copy.epoch();
    REQUIRE(a.best == b.best);
    REQUIRE(a.mean == b.mean);
    REQUIRE(a.species == b.species);
  }
  REQUIRE(pop.checkpoint() == copy.checkpoint());
  REQUIRE(pop.best_ever() == copy.best_ever());
}

TEST_CASE("population: a checkpoint with partly set fitness restores those values") {
  Population pop(small(), 3, 1, 8);
  pop.set_fitness(3, 0.1 + 0.2);
  Population copy = Population::restore(nlohmann::json::parse(pop.checkpoint().dump()));
  REQUIRE(copy.fitness(3) == 0.1 + 0.2);
  REQUIRE(std::isnan(copy.fitness(4)));
}

TEST_CASE("population: a damaged checkpoint is an InputError") {
  Population pop(small(), 3, 1, 8);
  nlohmann::json j = pop.checkpoint();
  j["species"][0]["members"].push_back(0);  // genome 0 twice, or in two species
  REQUIRE_THROWS_AS(Population::restore(j), morphodev::InputError);
  j = pop.checkpoint();
  j["parameters"]["bogus"] = 1;
  REQUIRE_THROWS_AS(Population::restore(j), morphodev::InputError);
  j = pop.checkpoint();
  j["genomes"].erase(0);
  REQUIRE_THROWS_AS(Population::restore(j), morphodev::InputError);
}

TEST_CASE("population: roulette selection and no innovations-forever also run") {
  NeatParameters p = small();
  p.parent_selection = ParentSelection::roulette;
  p.innovations_forever = false;
  Population pop(p, 3, 1, 12);
  for (int g = 0; g < 6; ++g) {
    evaluate(pop);
    pop.epoch();
  }
  for (const auto& g : pop.genomes()) REQUIRE_NOTHROW(g.check());
}

TEST_CASE("population: stagnant species get no offspring after species_dropoff_age") {
  NeatParameters p = small();
  p.species_dropoff_age = 0;  // any generation without improvement is too many
  p.stagnant_species = StagnantSpecies::drop;
  p.compat_threshold = 0.5;   // several species
  p.dynamic_compatibility = false;
  Population pop(p, 3, 1, 6);
  for (int g = 0; g < 6; ++g) {
    for (std::size_t i = 0; i < pop.genomes().size(); ++i) pop.set_fitness(i, 1.0);
    // Constant fitness: every species evaluated before stagnates; genome 0 holds the best.
    std::vector<int> doomed;
    for (const auto& s : pop.species()) {
      const bool has_best = std::find(s.members.begin(), s.members.end(), 0u) != s.members.end();
      if (s.age >= 1 && !has_best) doomed.push_back(s.id);
    }
    pop.epoch();
    for (const auto& s : pop.species()) {
      REQUIRE(std::find(doomed.begin(), doomed.end(), s.id) == doomed.end());
    }
  }
}

TEST_CASE("population: kill-worst removes the worst old species") {
  NeatParameters p = small();
  p.kill_worst_species = true;
  p.kill_worst_species_each = 1;
  p.kill_worst_age = 0;
  p.compat_threshold = 0.5;
  p.dynamic_compatibility = false;
  Population pop(p, 3, 1, 6);
  int killed = 0;
  for (int g = 0; g < 6; ++g) {
    evaluate(pop);
    int worst = -1;
    double worst_fitness = 0.0, best_fitness = -1.0;
    for (const auto& s : pop.species()) {
      double champion = -1.0;
      for (std::size_t m : s.members) champion = std::max(champion, pop.fitness(m));
      best_fitness = std::max(best_fitness, champion);
      if (worst < 0 || champion < worst_fitness) {
        worst = s.id;
        worst_fitness = champion;
      }
    }
    const bool applies = g > 0 && pop.species_count() > 1 && worst_fitness < best_fitness;
    pop.epoch();
    if (!applies) continue;
    ++killed;
    for (const auto& s : pop.species()) REQUIRE(s.id != worst);
  }
  REQUIRE(killed > 0);
}
