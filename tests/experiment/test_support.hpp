#pragma once

#include <filesystem>
#include <string>

#include "morphodev/experiment/config.hpp"
#include "morphodev/plugin_registry.hpp"
#include "plugin_test_support.hpp"

namespace morphodev::testing {

/// An experiment from tests/experiment/data.
ExperimentConfig test_experiment(const std::string& file_name);

/// A fresh, empty folder under the build tree for one test.
std::filesystem::path fresh_folder(const std::string& name);

/// One finished run of tiny.json in a fresh folder of that name (one per test case: CTest runs
/// test cases in parallel processes).
std::filesystem::path tiny_run(const std::string& name);

/// A file's text.
std::string read_text(const std::filesystem::path& file);

/// generations.csv without its wall-time column.
std::string generations_without_wall_time(const std::filesystem::path& file);

}  // namespace morphodev::testing
