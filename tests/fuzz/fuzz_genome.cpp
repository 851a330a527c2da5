// Genome files (bare genomes): the schema check, the genome, its network activated.
#include "fuzz_support.hpp"
#include "morphodev/io/json_schema.hpp"
#include "morphodev/neat/genome.hpp"
#include "morphodev/neat/network.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace morphodev;
  const auto document = fuzz::parse(data, size, "fuzz_genome.json");
  if (!document) return 0;
  if (!validate_json(*document, builtin_schema("genome.schema.json"), "fuzz_genome.json", "")
           .empty()) {
    return 0;
  }
  try {
    const neat::Genome genome = neat::Genome::from_json(*document, "fuzz_genome.json");
    neat::Network network(genome);
    std::vector<double> inputs(network.num_inputs(), 0.5);
    network.set_inputs(inputs.data(), inputs.size());
    for (int i = 0; i < 4; ++i) network.activate();
  } catch (const InputError&) {
  }
  return 0;
}
