#pragma once

/// @file
/// The NEAT core's own random number generator: xoshiro256** seeded by splitmix64, with its own
/// uniform, integer and normal draws, so that results do not depend on the standard library.

#include <array>
#include <cstddef>
#include <cstdint>

#include <nlohmann/json.hpp>

namespace morphodev::neat {

/// One step of splitmix64 on `state` (advances it); used for seeding and for deriving seeds.
std::uint64_t splitmix64(std::uint64_t& state);

/// xoshiro256** (Blackman & Vigna). Same seed, same sequence on every platform.
class Rng {
 public:
  /// A generator whose 256-bit state is filled from `seed` by splitmix64.
  explicit Rng(std::uint64_t seed = 0);
  /// The next 64 random bits.
  std::uint64_t next();
  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [0, n); n must be > 0 (unbiased, by rejection).
  std::size_t below(std::size_t n);
  /// True with probability p.
  bool chance(double p);
  /// Standard normal (Box-Muller, one value per call, no cached state).
  double normal();
  /// The internal state, for checkpoints.
  const std::array<std::uint64_t, 4>& state() const { return state_; }
  /// Replaces the internal state (from a checkpoint); an all-zero state is refused.
  void set_state(const std::array<std::uint64_t, 4>& state);
  /// The state as a JSON array of four unsigned integers.
  nlohmann::json to_json() const;
  /// A generator with the state read from to_json()'s output.
  /// @throws morphodev::InputError on malformed data.
  static Rng from_json(const nlohmann::json& j, const std::string& file = "",
                       const std::string& pointer = "");

 private:
  std::array<std::uint64_t, 4> state_{};
};

}  // namespace morphodev::neat
