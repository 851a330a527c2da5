// Suite files: lists of experiment files, or a base with variants (merge patches).
#include "config_internal.hpp"
#include "fuzz_support.hpp"
#include "morphodev/plugin_registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace morphodev;
  static const std::filesystem::path file =
      std::filesystem::path(MORPHODEV_SOURCE_DIR) / "experiments" / "paper_2020" / "fuzz.json";
  const auto document = fuzz::parse(data, size, file.string());
  if (!document) return 0;
  detail::check_suite(*document, file, PluginRegistry::instance());
  return 0;
}
