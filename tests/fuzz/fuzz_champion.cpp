// Champion files (a genome with its fitness and generation), as evaluate and robustness read
// them.
#include "fuzz_support.hpp"
#include "morphodev/experiment/results.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace morphodev;
  const auto document = fuzz::parse(data, size, "fuzz_champion.json");
  if (!document) return 0;
  try {
    champion_from_json(*document, "fuzz_champion.json");
  } catch (const InputError&) {
  }
  return 0;
}
