#pragma once

/// @file
/// The phenotype of a genome: neurons and enabled links in flat arrays, activated
/// synchronously like MultiNEAT's NeuralNetwork::Activate().

#include <cstddef>
#include <vector>

#include "morphodev/neat/genome.hpp"

namespace morphodev::neat {

/// A network built from a genome. activate() allocates nothing.
class Network {
 public:
  /// Builds the network of `genome` (disabled links left out). Neuron order: the genome's
  /// (inputs, then outputs, then hidden). Without `neuron_bias` the neurons' bias genes are
  /// ignored, as by MultiNEAT's Activate(). @throws std::invalid_argument on a genome without
  /// inputs or outputs.
  explicit Network(const Genome& genome, bool neuron_bias = true);
  /// Sets every activation to 0.
  void flush();
  /// Sets the input activations; n must equal num_inputs() (the bias input included: pass 1.0
  /// for it). @throws std::invalid_argument on a wrong n.
  void set_inputs(const double* values, std::size_t n);
  /// One synchronous step: every link reads the previous activations, then every non-input
  /// neuron becomes activation(sum of weighted inputs + bias, the bias 0 without neuron_bias).
  void activate();
  /// Feed-forward use: activate() until no activation changes (a fixed point; for an acyclic
  /// network after depth + 1 steps) or max_steps steps (0: 2 x neurons + 2). Returns the steps.
  int settle(int max_steps = 0);
  /// The output activations (num_outputs() values).
  const double* outputs() const { return activation_.data() + num_inputs_; }
  /// Output neurons.
  std::size_t num_outputs() const { return num_outputs_; }
  /// Input neurons, the bias input included.
  std::size_t num_inputs() const { return num_inputs_; }
  /// All neurons.
  std::size_t num_neurons() const { return activation_.size(); }
  /// Expressed (enabled) links.
  std::size_t num_links() const { return link_from_.size(); }
  /// Activation of neuron `index` (genome order).
  double activation(std::size_t index) const { return activation_.at(index); }

 private:
  std::size_t num_inputs_ = 0;
  std::size_t num_outputs_ = 0;
  std::vector<double> activation_;
  std::vector<double> previous_;
  std::vector<double> sum_;
  std::vector<double> bias_;
  std::vector<Activation> function_;
  std::vector<double> slope_;
  std::vector<int> link_from_;
  std::vector<int> link_to_;
  std::vector<double> link_weight_;
};

}  // namespace morphodev::neat
