#pragma once

/// @file
/// A species of a NEAT population.

#include <cstddef>
#include <vector>

#include "morphodev/neat/genome.hpp"

namespace morphodev::neat {

/// A group of compatible genomes that share fitness and reproduce among themselves.
struct Species {
  /// Unique in the run, in order of creation.
  int id = 0;
  /// Generations the species has existed (0 when created).
  int age = 0;
  /// Generations since its best fitness last improved by more than stagnation_delta.
  int gens_no_improvement = 0;
  /// Best fitness the species has reached (-infinity before its first evaluation).
  double best_fitness = 0.0;
  /// New genomes are compared with this one (the species' champion of the previous
  /// generation, or its founder).
  Genome representative;
  /// Indices into the population's current genomes.
  std::vector<std::size_t> members;
};

}  // namespace morphodev::neat
