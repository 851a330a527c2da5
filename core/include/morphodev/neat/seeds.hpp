#pragma once

/// @file
/// The one rule by which morphodev derives seeds (of runs, of experiments) from a seed.

#include <cstdint>
#include <string>

namespace morphodev::neat {

/// The seed of stream `index` (a run, an experiment) under `seed`: splitmix64's output for the
/// state seed + index * 0x9e3779b97f4a7c15.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index);

/// 64-bit FNV-1a hash of a text (the same on every platform), for deriving seeds from names.
std::uint64_t fnv1a64(const std::string& text);

}  // namespace morphodev::neat
