#include <catch2/catch.hpp>

#include <cmath>

#include "morphodev/errors.hpp"
#include "morphodev/neat/genome.hpp"
#include "morphodev/neat/innovation_database.hpp"
#include "morphodev/neat/network.hpp"
#include "morphodev/neat/rng.hpp"

using namespace morphodev::neat;

namespace {

struct Fixture {
  NeatParameters p;
  InnovationDatabase db{5};
  Rng rng{1};
  Genome make() { return Genome::minimal(3, 2, p, db, rng); }
};

/// True when the enabled links of g contain a cycle (self-loops included).
bool has_cycle(const Genome& g) {
  // Kahn's algorithm over enabled links.
  std::map<int, int> indegree;
  for (const auto& n : g.neurons()) indegree[n.id] = 0;
  for (const auto& l : g.links()) {
    if (l.enabled) ++indegree[l.to];
  }
  std::vector<int> ready;
  for (const auto& [id, d] : indegree) {
    if (d == 0) ready.push_back(id);
  }
  std::size_t done = 0;
  while (!ready.empty()) {
    const int n = ready.back();
    ready.pop_back();
    ++done;
    for (const auto& l : g.links()) {
      if (l.enabled && l.from == n && --indegree[l.to] == 0) ready.push_back(l.to);
    }
  }
  return done != indegree.size();
}

}  // namespace

TEST_CASE("genome: the initial genome links every input to every output, weights in +-1") {
  Fixture f;
  const Genome g = f.make();
  REQUIRE(g.num_inputs() == 3);
  REQUIRE(g.num_outputs() == 2);
  REQUIRE(g.num_hidden() == 0);
  REQUIRE(g.num_links() == 6);
  for (int i = 0; i < 3; ++i) {
    for (int o = 3; o < 5; ++o) REQUIRE(g.has_link(i, o));
  }
  for (const auto& l : g.links()) REQUIRE(std::fabs(l.weight) <= 1.0);
  REQUIRE(g.neurons()[2].type == NeuronType::bias);
  REQUIRE_NOTHROW(g.check());
}

TEST_CASE("genome: the same link gets the same innovation number in every genome") {
  Fixture f;
  const Genome a = f.make();
  const Genome b = f.make();
  REQUIRE(a.links().size() == b.links().size());
  for (std::size_t i = 0; i < a.links().size(); ++i) {
    REQUIRE(a.links()[i].innovation == b.links()[i].innovation);
    REQUIRE(a.links()[i].from == b.links()[i].from);
  }
  REQUIRE(a.links() != b.links());  // weights differ
}

TEST_CASE("genome: splitting the same link in two genomes reuses neuron id and innovations") {
  Fixture f;
  f.p.neuron_tries = 1000;
  Genome a = f.make();
  Genome b = f.make();
  // Split until both genomes have split the same original link.
  Rng r1(5), r2(5);  // same choices in both
  REQUIRE(a.mutate_add_neuron(f.p, f.db, r1));
  REQUIRE(b.mutate_add_neuron(f.p, f.db, r2));
  REQUIRE(a.num_hidden() == 1);
  REQUIRE(b.num_hidden() == 1);
  REQUIRE(a.neurons().back().id == b.neurons().back().id);
  std::vector<int> ia, ib;
  for (const auto& l : a.links()) ia.push_back(l.innovation);
  for (const auto& l : b.links()) ib.push_back(l.innovation);
  REQUIRE(ia == ib);
  // A different split gets a new id.
  Genome c = f.make();
  const int before = f.db.next_neuron_id();
  Rng r3(6);
  for (int k = 0; k < 20 && f.db.next_neuron_id() == before; ++k) {
    c = f.make();
    REQUIRE(c.mutate_add_neuron(f.p, f.db, r3));
  }
  REQUIRE(f.db.next_neuron_id() == before + 1);
}

TEST_CASE("genome: add-neuron disables the split link and keeps the signal path") {
  Fixture f;
  f.p.erase_split_link = false;
  Genome g = f.make();
  const auto before = g.links();
  REQUIRE(g.mutate_add_neuron(f.p, f.db, f.rng));
  REQUIRE(g.num_links() == 7);  // 6 - 1 disabled + 2 new
  REQUIRE(g.links().size() == 8);
  const NeuronGene& n = g.neurons().back();
  REQUIRE(n.type == NeuronType::hidden);
  int disabled = 0;
  for (const auto& l : g.links()) {
    if (!l.enabled) {
      ++disabled;
      REQUIRE(g.has_link(l.from, n.id));
      REQUIRE(g.has_link(n.id, l.to));
    }
  }
  REQUIRE(disabled == 1);
  REQUIRE_NOTHROW(g.check());
}

TEST_CASE("genome: with recurrent_prob 0 added links never close a cycle") {
  Fixture f;
  f.p.recurrent_prob = 0.0;
  Genome g = f.make();
  for (int i = 0; i < 60; ++i) {
    if (i % 3 == 0) g.mutate_add_neuron(f.p, f.db, f.rng);
    g.mutate_add_link(f.p, f.db, f.rng);
  }
  REQUIRE(g.num_hidden() > 5);
  REQUIRE_FALSE(has_cycle(g));
  for (const auto& l : g.links()) REQUIRE_FALSE(l.recurrent);
  REQUIRE_NOTHROW(g.check());
}

TEST_CASE("genome: recurrent links close cycles and loop probability 1 makes self-loops") {
  Fixture f;
  f.p.recurrent_prob = 1.0;
  f.p.recurrent_loop_prob = 1.0;
  Genome g = f.make();
  REQUIRE(g.mutate_add_link(f.p, f.db, f.rng));
  const LinkGene& loop = g.links().back();
  REQUIRE(loop.from == loop.to);
  REQUIRE(loop.recurrent);
  f.p.recurrent_loop_prob = 0.0;
  g.mutate_add_neuron(f.p, f.db, f.rng);
  g.mutate_add_neuron(f.p, f.db, f.rng);
  bool added = false;
  for (int i = 0; i < 10; ++i) added = g.mutate_add_link(f.p, f.db, f.rng) || added;
  REQUIRE(added);
  for (const auto& l : g.links()) {
    if (l.recurrent && l.from != l.to) REQUIRE(has_cycle(g));
  }
}

TEST_CASE("genome: remove-link deletes one enabled link and orphan hidden neurons") {
  Fixture f;
  Genome g = f.make();
  const int links = g.num_links();
  REQUIRE(g.mutate_remove_link(f.rng));
  REQUIRE(g.num_links() == links - 1);
  Genome h = f.make();
  h.mutate_add_neuron(f.p, f.db, f.rng);
  while (h.mutate_remove_link(f.rng)) {
  }
  REQUIRE(h.num_links() == 0);
  REQUIRE(h.num_hidden() == 0);  // the hidden neuron went with its last link
  REQUIRE_NOTHROW(h.check());
}

TEST_CASE("genome: remove-simple-neuron undoes a split by joining its ends") {
  Fixture f;
  Genome g = f.make();
  REQUIRE_FALSE(g.mutate_remove_simple_neuron(f.db, f.rng));
  REQUIRE(g.mutate_add_neuron(f.p, f.db, f.rng));
  // The split link still exists (disabled), so the neuron has a disabled sibling, not a link of
  // its own: it is simple.
  REQUIRE(g.mutate_remove_simple_neuron(f.db, f.rng));
  REQUIRE(g.num_hidden() == 0);
  REQUIRE_NOTHROW(g.check());
}

TEST_CASE("genome: weight and bias mutations change values and clamp them to the ranges") {
  Fixture f;
  f.p.weight_mutation_max_power = 100.0;
  f.p.bias_mutation_max_power = 100.0;
  f.p.mutate_weights_severe_prob = 0.0;
  Genome g = f.make();
  const Genome before = g;
  for (int i = 0; i < 30; ++i) {
    REQUIRE(g.mutate_weights(f.p, f.rng));
    REQUIRE(g.mutate_biases(f.p, f.rng));
  }
  REQUIRE(g != before);
  bool at_bound = false;
  for (const auto& l : g.links()) {
    REQUIRE(std::fabs(l.weight) <= f.p.max_weight);
    at_bound = at_bound || std::fabs(l.weight) == f.p.max_weight;
  }
  REQUIRE(at_bound);
  for (const auto& n : g.neurons()) {
    REQUIRE(n.bias >= f.p.min_neuron_bias);
    REQUIRE(n.bias <= f.p.max_neuron_bias);
  }
}

TEST_CASE("genome: multipoint crossover keeps matching genes and the fitter parent's others") {
  Fixture f;
  Genome a = f.make();
  Genome b = f.make();
  for (int i = 0; i < 6; ++i) {
    a.mutate(f.p, f.db, f.rng);
    b.mutate(f.p, f.db, f.rng);
  }
  const Genome child = Genome::crossover(a, 2.0, b, 1.0, true, f.p, f.rng);
  REQUIRE(child.links().size() == a.links().size());
  REQUIRE(child.neurons().size() == a.neurons().size());
  for (std::size_t i = 0; i < child.links().size(); ++i) {
    const LinkGene& c = child.links()[i];
    REQUIRE(c.innovation == a.links()[i].innovation);
    const LinkGene* m = nullptr;
    for (const auto& l : b.links()) {
      if (l.innovation == c.innovation) m = &l;
    }
    if (m) {
      REQUIRE((c.weight == a.links()[i].weight || c.weight == m->weight));
    } else {
      REQUIRE(c.weight == a.links()[i].weight);
    }
  }
  REQUIRE_NOTHROW(child.check());
  // The other parent fitter: the child takes its structure.
  const Genome other = Genome::crossover(a, 1.0, b, 2.0, true, f.p, f.rng);
  REQUIRE(other.links().size() == b.links().size());
}

TEST_CASE("genome: averaging crossover averages the weights of matching genes") {
  Fixture f;
  const Genome a = f.make();
  const Genome b = f.make();
  const Genome child = Genome::crossover(a, 1.0, b, 1.0, false, f.p, f.rng);
  for (std::size_t i = 0; i < child.links().size(); ++i) {
    REQUIRE(child.links()[i].weight == 0.5 * (a.links()[i].weight + b.links()[i].weight));
  }
}

TEST_CASE("genome: compatibility distance counts excess, disjoint, weight and bias terms") {
  Fixture f;
  f.p.normalize_genome_size = false;
  f.p.erase_split_link = false;
  Genome a = f.make();
  REQUIRE(a.distance(a, f.p) == 0.0);
  Genome b = a;
  b.mutate_add_neuron(f.p, f.db, f.rng);  // 2 excess links in b; split link disabled, same weight
  NeatParameters only_excess = f.p;
  only_excess.weight_diff_coeff = 0.0;
  only_excess.bias_diff_coeff = 0.0;
  REQUIRE(a.distance(b, only_excess) == Approx(2.0 * only_excess.excess_coeff));
  REQUIRE(b.distance(a, only_excess) == a.distance(b, only_excess));
  Genome c = a;
  c.mutate_weights(f.p, f.rng);
  double expected = 0.0;
  for (std::size_t i = 0; i < a.links().size(); ++i) {
    expected += std::fabs(a.links()[i].weight - c.links()[i].weight);
  }
  expected = f.p.weight_diff_coeff * expected / a.links().size();
  REQUIRE(a.distance(c, f.p) == Approx(expected));
}

TEST_CASE("genome: JSON round trip through text is exact and rebuilds the same network") {
  Fixture f;
  Genome g = f.make();
  for (int i = 0; i < 25; ++i) g.mutate(f.p, f.db, f.rng);
  f.p.recurrent_prob = 1.0;
  g.mutate_add_link(f.p, f.db, f.rng);
  const Genome back = Genome::from_json(nlohmann::json::parse(g.to_json().dump()));
  REQUIRE(back == g);
  Network n1(g), n2(back);
  const double in[3] = {0.3, -0.7, 1.0};
  for (int step = 0; step < 5; ++step) {
    n1.set_inputs(in, 3);
    n2.set_inputs(in, 3);
    n1.activate();
    n2.activate();
    for (std::size_t o = 0; o < n1.num_outputs(); ++o) REQUIRE(n1.outputs()[o] == n2.outputs()[o]);
  }
}

TEST_CASE("genome: bad genome JSON is an InputError naming the pointer") {
  Fixture f;
  const nlohmann::json good = f.make().to_json();
  auto pointer_of = [](const nlohmann::json& j) {
    try {
      Genome::from_json(j, "g.json", "");
    } catch (const morphodev::InputError& e) {
      return e.problems()[0].pointer;
    }
    return std::string("<no error>");
  };
  nlohmann::json j = good;
  j["links"][0]["to"] = 0;  // into an input
  REQUIRE(pointer_of(j) == "");
  j = good;
  j["links"][1]["weight"] = "heavy";
  REQUIRE(pointer_of(j) == "/links/1/weight");
  j = good;
  j["neurons"][3]["colour"] = "red";
  REQUIRE(pointer_of(j) == "/neurons/3/colour");
  j = good;
  j["neurons"][4]["activation"] = "sine";
  REQUIRE(pointer_of(j) == "/neurons/4/activation");
  j = good;
  j.erase("links");
  REQUIRE(pointer_of(j) == "/links");
}
