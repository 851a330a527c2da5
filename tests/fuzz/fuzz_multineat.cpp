// MultiNEAT genome import (`morphodev genome import`): the protocol-0 pickle reader, the boost
// text archive and Genome::Save() readers, the conversion to a morphodev genome, its JSON and
// its network activated.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "morphodev/errors.hpp"
#include "morphodev/io/json_schema.hpp"
#include "morphodev/neat/multineat_import.hpp"
#include "morphodev/neat/network.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace morphodev;
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const bool keep_biases : {false, true}) {
    try {
      const neat::MultiNeatGenome source =
          neat::parse_multineat_genome(text, "fuzz_multineat.pkl");
      neat::MultiNeatImportOptions options;
      options.keep_biases = keep_biases;
      const neat::Genome genome = neat::to_morphodev_genome(source, options, "fuzz_multineat.pkl");
      // What `genome import` writes must pass `validate` and read back as the same genome.
      const nlohmann::json written = genome.to_json();
      if (!validate_json(written, builtin_schema("genome.schema.json"), "fuzz_multineat.json", "")
               .empty()) {
        __builtin_trap();
      }
      if (neat::Genome::from_json(written, "fuzz_multineat.json").to_json() != written) {
        __builtin_trap();
      }
      neat::Network network(genome);
      std::vector<double> inputs(network.num_inputs(), 0.5);
      network.set_inputs(inputs.data(), inputs.size());
      for (int i = 0; i < 4; ++i) network.activate();
    } catch (const InputError& e) {
      // Only the MultiNEAT file may be refused; a refusal of the genome written is a finding.
      if (e.problems().empty() || e.problems()[0].file != "fuzz_multineat.pkl") __builtin_trap();
      return 0;  // refused with a pointer, as it must
    }
  }
  return 0;
}
