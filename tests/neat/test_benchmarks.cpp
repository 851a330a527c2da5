#include <catch2/catch.hpp>

#include <cmath>

#include "morphodev/neat/benchmarks.hpp"
#include "morphodev/neat/innovation_database.hpp"
#include "morphodev/neat/rng.hpp"

using namespace morphodev::neat;
using bench::DoublePole;

TEST_CASE("double pole: the upright state with no force is an equilibrium") {
  DoublePole cart(DoublePole::State{0, 0, 0, 0, 0, 0});
  for (int i = 0; i < 500; ++i) cart.step(0.5);
  for (double v : cart.state()) REQUIRE(std::fabs(v) < 1e-12);
  REQUIRE_FALSE(cart.failed());
}

TEST_CASE("double pole: a tilted pole falls further without control and the cart fails") {
  DoublePole cart;
  const double start = cart.state()[2];
  int steps = 0;
  while (!cart.failed() && steps < 10000) {
    cart.step(0.5);
    ++steps;
  }
  REQUIRE(cart.failed());
  REQUIRE(steps < 1000);
  REQUIRE(std::fabs(cart.state()[2]) > std::fabs(start));
}

TEST_CASE("double pole: from the NEAT code's start an uncontrolled cart lasts longer") {
  const bench::PoleSetup code = bench::neat_code_setup();
  const bench::PoleSetup gruau = bench::gruau_setup();
  REQUIRE(code.bias_input == 0.5);
  REQUIRE(gruau.bias_input == 1.0);
  REQUIRE(DoublePole::start_at(gruau.start_angle) == DoublePole::standard_start());
  auto steps_to_fail = [](double angle) {
    DoublePole cart(DoublePole::start_at(angle));
    REQUIRE(cart.state()[2] == angle);
    int steps = 0;
    while (!cart.failed() && steps < 10000) {
      cart.step(0.5);
      ++steps;
    }
    return steps;
  };
  REQUIRE(code.start_angle < gruau.start_angle);
  REQUIRE(steps_to_fail(code.start_angle) > steps_to_fail(gruau.start_angle));
}

TEST_CASE("double pole: pushing right accelerates the cart right and tips the poles left") {
  DoublePole cart(DoublePole::State{0, 0, 0, 0, 0, 0});
  cart.step(1.0);
  REQUIRE(cart.state()[1] > 0.0);
  REQUIRE(cart.state()[3] < 0.0);
  REQUIRE(cart.state()[5] < 0.0);
}

TEST_CASE("xor: a hand-made XOR network is solved, the initial genome is not") {
  // out = a + b - 2 h, h = a AND b, with steep sigmoids.
  Genome g;
  g.add_neuron({0, NeuronType::input, 0.0, Activation::linear, 1.0});
  g.add_neuron({1, NeuronType::input, 0.0, Activation::linear, 1.0});
  g.add_neuron({2, NeuronType::bias, 0.0, Activation::linear, 1.0});
  g.add_neuron({3, NeuronType::output, 0.0, Activation::unsigned_sigmoid, 4.9});
  g.add_neuron({4, NeuronType::hidden, 0.0, Activation::unsigned_sigmoid, 4.9});
  g.add_link({0, 0, 3, 2.0, true, false, {}});
  g.add_link({1, 1, 3, 2.0, true, false, {}});
  g.add_link({2, 2, 3, -1.0, true, false, {}});
  g.add_link({3, 0, 4, 2.0, true, false, {}});
  g.add_link({4, 1, 4, 2.0, true, false, {}});
  g.add_link({5, 2, 4, -3.0, true, false, {}});
  g.add_link({6, 4, 3, -4.0, true, false, {}});
  bool solved = false;
  const double fitness = bench::xor_fitness(g, solved);
  REQUIRE(solved);
  REQUIRE(fitness > 9.0);
  REQUIRE(fitness <= 16.0);
  NeatParameters p = bench::xor_parameters();
  InnovationDatabase db(4);
  Rng rng(1);
  bench::xor_fitness(Genome::minimal(3, 1, p, db, rng), solved);
  REQUIRE_FALSE(solved);
}

TEST_CASE("xor: a run with one seed gives the same result twice") {
  const auto a = bench::run_xor(bench::xor_parameters(), 5, 8);
  const auto b = bench::run_xor(bench::xor_parameters(), 5, 8);
  REQUIRE(a.solved == b.solved);
  REQUIRE(a.evaluations == b.evaluations);
  REQUIRE(a.solution == b.solution);
  REQUIRE(a.evaluations <= 8 * 150);
}

TEST_CASE("benchmarks: run seeds differ per run and repeat per seed") {
  REQUIRE(bench::run_seed(1, 0) != bench::run_seed(1, 1));
  REQUIRE(bench::run_seed(1, 3) == bench::run_seed(1, 3));
}
