#include "morphodev/neat/seeds.hpp"

#include "morphodev/neat/rng.hpp"

namespace morphodev::neat {

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t index) {
  std::uint64_t state = seed + 0x9e3779b97f4a7c15ULL * (index - 1);  // splitmix64 adds one more
  return splitmix64(state);
}

std::uint64_t fnv1a64(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

}  // namespace morphodev::neat
