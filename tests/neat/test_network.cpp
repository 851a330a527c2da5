#include <catch2/catch.hpp>

#include <cmath>

#include "morphodev/neat/genome.hpp"
#include "morphodev/neat/network.hpp"

using namespace morphodev::neat;

namespace {

double sigmoid(double x) {
  return 1.0 / (1.0 + std::exp(-x));
}

/// in(0), bias(1) -> hidden(3) -> out(2), plus bias -> out; hidden has bias 0.5.
Genome chain(bool self_loop) {
  Genome g;
  g.add_neuron({0, NeuronType::input, 0.0, Activation::linear, 1.0});
  g.add_neuron({1, NeuronType::bias, 0.0, Activation::linear, 1.0});
  g.add_neuron({2, NeuronType::output, -0.25, Activation::unsigned_sigmoid, 1.0});
  g.add_neuron({3, NeuronType::hidden, 0.5, Activation::unsigned_sigmoid, 1.0});
  g.add_link({0, 0, 3, 2.0, true, false, {}});
  g.add_link({1, 3, 2, -1.5, true, false, {}});
  g.add_link({2, 1, 2, 0.75, true, false, {}});
  if (self_loop) g.add_link({3, 3, 3, 0.5, true, true, {}});
  return g;
}

}  // namespace

TEST_CASE("network: one activate() is one synchronous step reading previous activations") {
  Network n(chain(false));
  const double in[2] = {1.0, 1.0};
  n.flush();
  n.set_inputs(in, 2);
  n.activate();
  // Step 1: the output still sees the hidden neuron's previous activation (0).
  const double h1 = sigmoid(2.0 * 1.0 + 0.5);
  REQUIRE(n.outputs()[0] == Approx(sigmoid(-0.25 + 0.75)));
  REQUIRE(n.activation(3) == Approx(h1));
  n.activate();
  REQUIRE(n.outputs()[0] == Approx(sigmoid(-0.25 + 0.75 - 1.5 * h1)));
}

TEST_CASE("network: flush sets every activation back to zero") {
  Network n(chain(true));
  const double in[2] = {0.4, 1.0};
  n.set_inputs(in, 2);
  n.activate();
  n.activate();
  n.flush();
  for (std::size_t i = 0; i < n.num_neurons(); ++i) REQUIRE(n.activation(i) == 0.0);
}

TEST_CASE("network: settle reaches the feed-forward value of an acyclic network") {
  Network n(chain(false));
  const double in[2] = {-0.3, 1.0};
  n.flush();
  n.set_inputs(in, 2);
  const int steps = n.settle();
  const double h = sigmoid(2.0 * -0.3 + 0.5);
  REQUIRE(n.outputs()[0] == Approx(sigmoid(-0.25 + 0.75 - 1.5 * h)));
  REQUIRE(steps == 3);  // depth 2, plus the step that confirms nothing changed
}

TEST_CASE("network: a self-loop feeds the neuron's previous activation back") {
  Network n(chain(true));
  const double in[2] = {0.0, 1.0};
  n.flush();
  n.set_inputs(in, 2);
  n.activate();
  const double h1 = sigmoid(0.5);
  REQUIRE(n.activation(3) == Approx(h1));
  n.activate();
  REQUIRE(n.activation(3) == Approx(sigmoid(0.5 + 0.5 * h1)));
}

TEST_CASE("network: disabled links are not expressed and wrong input counts are refused") {
  Genome g = chain(false);
  Genome h;
  for (const auto& n : g.neurons()) h.add_neuron(n);
  for (auto l : g.links()) {
    l.enabled = l.innovation != 1;
    h.add_link(l);
  }
  Network n(h);
  REQUIRE(n.num_links() == 2);
  const double in[2] = {1.0, 1.0};
  n.set_inputs(in, 2);
  n.settle();
  REQUIRE(n.outputs()[0] == Approx(sigmoid(0.5)));
  REQUIRE_THROWS_AS(n.set_inputs(in, 1), std::invalid_argument);
}

TEST_CASE("network: activation functions") {
  for (auto [f, expected] : std::vector<std::pair<Activation, double>>{
           {Activation::unsigned_sigmoid, sigmoid(2 * 0.5)},
           {Activation::signed_sigmoid, 2 * sigmoid(2 * 0.5) - 1},
           {Activation::tanh, std::tanh(2 * 0.5)},
           {Activation::linear, 2 * 0.5},
           {Activation::relu, 2 * 0.5}}) {
    Genome g;
    g.add_neuron({0, NeuronType::bias, 0.0, Activation::linear, 1.0});
    g.add_neuron({1, NeuronType::output, 0.0, f, 2.0});
    g.add_link({0, 0, 1, 0.5, true, false, {}});
    Network n(g);
    const double in[1] = {1.0};
    n.set_inputs(in, 1);
    n.activate();
    REQUIRE(n.outputs()[0] == Approx(expected));
  }
}
