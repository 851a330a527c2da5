#include "test_support.hpp"

#include "morphodev/experiment/runner.hpp"

#include <fstream>
#include <sstream>

namespace morphodev::testing {

ExperimentConfig test_experiment(const std::string& file_name) {
  return load_experiment(
      std::filesystem::path(MORPHODEV_SOURCE_DIR) / "tests" / "experiment" / "data" / file_name,
      build_plugins());
}

std::filesystem::path fresh_folder(const std::string& name) {
  const std::filesystem::path folder =
      std::filesystem::path(MORPHODEV_BINARY_DIR) / "tests" / "experiment" / "work" / name;
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  return folder;
}

std::filesystem::path tiny_run(const std::string& name) {
  const std::filesystem::path folder = fresh_folder(name);
  RunOptions options;
  options.out = folder;
  options.progress = false;
  options.runs = 1;
  run_experiment(test_experiment("tiny.json"), build_plugins(), options);
  return folder;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string generations_without_wall_time(const std::filesystem::path& file) {
  std::istringstream in(read_text(file));
  std::string line, result;
  while (std::getline(in, line)) result += line.substr(0, line.rfind(',')) + "\n";
  return result;
}

}  // namespace morphodev::testing
