#pragma once

/// @file
/// Reading a results folder back: the resolved experiment, the run folders, the champions.

#include <filesystem>
#include <string>
#include <vector>

#include "morphodev/experiment/config.hpp"
#include "morphodev/neat/genome.hpp"
#include "morphodev/plugin_registry.hpp"

namespace morphodev {

/// A run's best genome, as written to run-NN/champion.json.
struct Champion {
  /// The genome.
  neat::Genome genome;
  /// Its recorded fitness.
  double fitness = 0.0;
  /// The generation it was evaluated in (its morphology).
  int generation = 0;
  /// 1-based run number (0 when unknown).
  int run = 0;
  /// The file it came from.
  std::filesystem::path file;
};

/// Reads a champion file, or a bare genome file (fitness and generation then 0).
/// @throws InputError naming the file and pointer.
Champion read_champion(const std::filesystem::path& file);

/// The same, from a parsed document that came from `file`.
/// @throws InputError naming the file and pointer.
Champion champion_from_json(const nlohmann::json& document, const std::filesystem::path& file);

/// Whether the folder holds one experiment's results (experiment.json and summary.csv or runs).
bool is_experiment_results(const std::filesystem::path& folder);

/// The experiment result folders of a suite's output folder, sorted by name.
std::vector<std::filesystem::path> experiment_results_in(const std::filesystem::path& suite);

/// The run-NN folders of an experiment's results, sorted.
std::vector<std::filesystem::path> run_folders(const std::filesystem::path& experiment);

/// Loads OUT/experiment.json as an experiment (with the plugin versions it records checked
/// against the loaded plugins; a mismatch is reported as an InputError). The robot is the copy
/// embedded in it when there is one (see robot_notice()).
ExperimentConfig load_results_experiment(const std::filesystem::path& experiment,
                                         const PluginRegistry& plugins);

/// What to tell the user about the robot a re-evaluation of `config` uses: that the copy
/// embedded in config.source_file is used while the robot file on disk differs from it or is
/// gone, or (no copy embedded, as in results made before morphodev recorded one) that the robot
/// file is used as it is now. Empty when the embedded copy equals the file on disk.
std::string robot_notice(const ExperimentConfig& config);

}  // namespace morphodev
