// Checkpoints: the checks --resume makes, the population restored, one more generation.
#include <fstream>

#include <unistd.h>

#include "fuzz_support.hpp"
#include "morphodev/neat/population.hpp"
#include "run_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace morphodev;
  static const std::filesystem::path file =
      (std::filesystem::is_directory("/dev/shm") ? std::filesystem::path("/dev/shm")
                                                : std::filesystem::temp_directory_path()) /
      ("morphodev-fuzz-checkpoint-" + std::to_string(::getpid()) + ".json");
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  // The run, seed and generations of the seed corpus (tests/experiment/data/tiny.json run 1).
  const detail::RunIdentity identity{1, 0, 1000};
  detail::check_checkpoint(file, identity);
  const auto document = fuzz::parse(data, size, file.string());
  if (!document || !document->is_object() || !document->contains("population")) return 0;
  try {
    neat::Population population = neat::Population::restore(document->at("population"));
    for (std::size_t i = 0; i < population.genomes().size(); ++i) {
      population.set_fitness(i, static_cast<double>(i % 7));
    }
    population.epoch();
    population.checkpoint();
  } catch (const InputError&) {
  }
  return 0;
}
