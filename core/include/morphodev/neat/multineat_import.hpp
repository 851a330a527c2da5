#pragma once

/// @file
/// Import of genomes saved by MultiNEAT (the 2018-2019 versions the IJCNN 2020 study ran):
/// a Python pickle of a MultiNEAT Genome (protocol 0, its state a boost::serialization text
/// archive), that bare text archive, or the text file Genome::Save() writes. The genome becomes
/// a morphodev genome that computes the same network.

#include <filesystem>
#include <string>
#include <vector>

#include "morphodev/neat/genome.hpp"

namespace morphodev::neat {

/// A MultiNEAT NeuronGene, as serialized (field names are MultiNEAT's).
struct MultiNeatNeuron {
  /// m_ID (1-based in MultiNEAT).
  int id = 0;
  /// m_Type: 1 input, 2 bias, 3 hidden, 4 output.
  int type = 0;
  /// m_A, the activation's slope.
  double a = 1.0;
  /// m_B, the activation's shift.
  double b = 0.0;
  /// m_TimeConstant (leaky integrators only).
  double time_constant = 0.0;
  /// m_Bias; NeuralNetwork::Activate() does not use it.
  double bias = 0.0;
  /// m_ActFunction (MultiNEAT's ActivationFunction enum: 0 signed sigmoid, 1 unsigned sigmoid,
  /// 2 tanh, 11 linear, 12 relu, others unsupported).
  int activation = 1;
  /// m_SplitY (the neuron's depth position).
  double split_y = 0.0;
};

/// A MultiNEAT LinkGene, as serialized.
struct MultiNeatLink {
  /// m_FromNeuronID.
  int from = 0;
  /// m_ToNeuronID.
  int to = 0;
  /// m_InnovationID.
  int innovation = 0;
  /// m_IsRecurrent.
  bool recurrent = false;
  /// m_Weight.
  double weight = 0.0;
};

/// A MultiNEAT Genome as read from a file.
struct MultiNeatGenome {
  /// Which of the three formats the file was: "pickle", "archive" or "save".
  std::string format;
  /// m_ID.
  int id = 0;
  /// m_NeuronGenes in file order.
  std::vector<MultiNeatNeuron> neurons;
  /// m_LinkGenes in file order.
  std::vector<MultiNeatLink> links;
  /// m_NumInputs and m_NumOutputs (-1 when the format does not store them: Save()).
  int num_inputs = -1;
  /// See num_inputs.
  int num_outputs = -1;
  /// m_Fitness and whether the format stores it (the archive does, Save() does not).
  double fitness = 0.0;
  /// See fitness.
  bool has_fitness = false;
};

/// Reads a MultiNEAT genome file of any of the three formats (told apart by their first bytes).
/// @throws InputError "FILE: /pointer: what was expected"; pointers name MultiNEAT's fields,
/// e.g. "/m_NeuronGenes/3/m_ActFunction"; pickle-level problems name the byte.
MultiNeatGenome read_multineat_genome(const std::filesystem::path& file);

/// The same from text already read (`file` names it in messages).
MultiNeatGenome parse_multineat_genome(const std::string& text, const std::string& file);

/// How a MultiNEAT genome becomes a morphodev genome.
struct MultiNeatImportOptions {
  /// Copy MultiNEAT's neuron biases into the genome. MultiNEAT's Activate() never added them
  /// (they only entered the compatibility distance), so by default they are written as 0 and
  /// the network computes exactly what MultiNEAT's did whatever the experiment's bias setting.
  bool keep_biases = false;
};

/// The morphodev genome of a MultiNEAT genome: neuron ids m_ID - 1 (inputs, the bias input
/// last, outputs in MultiNEAT's order, then hidden neurons), links sorted by innovation, every
/// link enabled (MultiNEAT has no disabled genes), slope m_A.
/// @throws InputError when the genome has no exact morphodev equivalent (a shifted or
/// unsupported activation, no or several bias inputs, inputs not first, a duplicate link...).
Genome to_morphodev_genome(const MultiNeatGenome& genome, const MultiNeatImportOptions& options,
                           const std::string& file);

}  // namespace morphodev::neat
