// Experiment files through validation and resolution (the schema, the plugins' parameters,
// the robot it names, the NEAT parameters).
#include "config_internal.hpp"
#include "fuzz_support.hpp"
#include "morphodev/plugin_registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace morphodev;
  // Relative robot paths resolve as from an experiment in experiments/.
  static const std::filesystem::path file =
      std::filesystem::path(MORPHODEV_SOURCE_DIR) / "experiments" / "fuzz.json";
  const auto document = fuzz::parse(data, size, file.string());
  if (!document) return 0;
  std::vector<Problem> problems;
  detail::parse_experiment_into(*document, file, PluginRegistry::instance(), &problems);
  return 0;
}
