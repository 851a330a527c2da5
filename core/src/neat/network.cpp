#include "morphodev/neat/network.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace morphodev::neat {
namespace {

double apply(Activation f, double slope, double x) {
  switch (f) {
    case Activation::unsigned_sigmoid:
      return 1.0 / (1.0 + std::exp(-slope * x));
    case Activation::signed_sigmoid:
      return 2.0 / (1.0 + std::exp(-slope * x)) - 1.0;
    case Activation::tanh:
      return std::tanh(slope * x);
    case Activation::linear:
      return slope * x;
    case Activation::relu:
      return std::max(0.0, slope * x);
  }
  return 0.0;
}

}  // namespace

Network::Network(const Genome& genome, bool neuron_bias) {
  const auto& neurons = genome.neurons();
  for (const NeuronGene& n : neurons) {
    if (n.type == NeuronType::input || n.type == NeuronType::bias) ++num_inputs_;
    if (n.type == NeuronType::output) ++num_outputs_;
  }
  if (num_inputs_ == 0 || num_outputs_ == 0) {
    throw std::invalid_argument("Network: the genome needs inputs and outputs");
  }
  const std::size_t size = neurons.size();
  activation_.assign(size, 0.0);
  previous_.assign(size, 0.0);
  sum_.assign(size, 0.0);
  bias_.resize(size);
  function_.resize(size);
  slope_.resize(size);
  for (std::size_t i = 0; i < size; ++i) {
    const bool is_input = i < num_inputs_;
    const bool is_output = i >= num_inputs_ && i < num_inputs_ + num_outputs_;
    const NeuronType t = neurons[i].type;
    if (is_input != (t == NeuronType::input || t == NeuronType::bias) ||
        is_output != (t == NeuronType::output)) {
      throw std::invalid_argument("Network: neurons must be inputs, outputs, hidden in id order");
    }
    bias_[i] = neuron_bias ? neurons[i].bias : 0.0;
    function_[i] = neurons[i].activation;
    slope_[i] = neurons[i].slope;
  }
  auto index_of = [&](int id) {
    auto it = std::lower_bound(neurons.begin(), neurons.end(), id,
                               [](const NeuronGene& n, int key) { return n.id < key; });
    if (it == neurons.end() || it->id != id) {
      throw std::invalid_argument("Network: link to missing neuron " + std::to_string(id));
    }
    return static_cast<int>(it - neurons.begin());
  };
  for (const LinkGene& l : genome.links()) {
    if (!l.enabled) continue;
    const int to = index_of(l.to);
    if (static_cast<std::size_t>(to) < num_inputs_) {
      throw std::invalid_argument("Network: link into an input");
    }
    link_from_.push_back(index_of(l.from));
    link_to_.push_back(to);
    link_weight_.push_back(l.weight);
  }
}

void Network::flush() {
  std::fill(activation_.begin(), activation_.end(), 0.0);
  std::fill(sum_.begin(), sum_.end(), 0.0);
}

void Network::set_inputs(const double* values, std::size_t n) {
  if (n != num_inputs_) {
    throw std::invalid_argument("Network::set_inputs: expected " + std::to_string(num_inputs_) +
                                " values (the bias included), got " + std::to_string(n));
  }
  std::copy(values, values + n, activation_.begin());
}

void Network::activate() {
  const std::size_t size = activation_.size();
  double* sum = sum_.data();
  const double* act = activation_.data();
  for (std::size_t i = num_inputs_; i < size; ++i) sum[i] = bias_[i];
  const std::size_t links = link_from_.size();
  const int* from = link_from_.data();
  const int* to = link_to_.data();
  const double* weight = link_weight_.data();
  for (std::size_t l = 0; l < links; ++l) sum[to[l]] += act[from[l]] * weight[l];
  for (std::size_t i = num_inputs_; i < size; ++i) {
    activation_[i] = apply(function_[i], slope_[i], sum[i]);
  }
}

int Network::settle(int max_steps) {
  if (max_steps <= 0) max_steps = 2 * static_cast<int>(activation_.size()) + 2;
  int steps = 0;
  while (steps < max_steps) {
    previous_ = activation_;  // same size: a copy, no allocation
    activate();
    ++steps;
    if (previous_ == activation_) break;
  }
  return steps;
}

}  // namespace morphodev::neat
