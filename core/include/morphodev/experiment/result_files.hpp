#pragma once

/// @file
/// The files of a results folder, stated once: folder and file names, the columns of every CSV
/// file, the writers of their rows, and the JSON documents champion.json and checkpoint.json
/// (schemas/champion.schema.json, schemas/checkpoint.schema.json) with their checked readers.
/// tools/analysis/morphodev_analysis/result_files.py states the same for Python; a test keeps
/// the two equal. docs/user-guide.md ("Results") describes the files for users.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphodev/errors.hpp"
#include "morphodev/experiment/runner.hpp"
#include "morphodev/neat/population.hpp"
#include "morphodev/robot_model.hpp"

namespace morphodev::result_files {

/// OUT/experiment.json: the resolved experiment.
inline constexpr const char* kExperimentFile = "experiment.json";
/// OUT/summary.csv: one line per finished run.
inline constexpr const char* kSummaryFile = "summary.csv";
/// OUT/robustness.csv (default of `morphodev robustness`).
inline constexpr const char* kRobustnessFile = "robustness.csv";
/// OUT/run-NN/generations.csv: one line per generation.
inline constexpr const char* kGenerationsFile = "generations.csv";
/// OUT/run-NN/species.csv: the species of every generation.
inline constexpr const char* kSpeciesFile = "species.csv";
/// OUT/run-NN/champion.json: the run's best genome.
inline constexpr const char* kChampionFile = "champion.json";
/// OUT/run-NN/checkpoint.json: the state to resume from.
inline constexpr const char* kCheckpointFile = "checkpoint.json";
/// OUT/run-NN/checkpoint.prev.json: the checkpoint of the generation before.
inline constexpr const char* kPreviousCheckpointFile = "checkpoint.prev.json";
/// The "format" of checkpoint.json.
inline constexpr const char* kCheckpointFormat = "morphodev-checkpoint-1";

/// "run-NN" (two digits at least) for a 1-based run number.
std::string run_folder_name(int run);

/// The run number of a "run-NN" folder name, or nothing for any other name.
std::optional<int> run_number(const std::string& folder_name);

/// generations.csv columns before the robot's morphology parameters.
const std::vector<std::string>& generations_leading_columns();
/// generations.csv columns after the morphology parameters.
const std::vector<std::string>& generations_trailing_columns();
/// Every generations.csv column for a robot: leading, its morphology parameters in the robot's
/// order, trailing.
std::vector<std::string> generations_columns(const RobotModel& robot);
/// species.csv columns.
const std::vector<std::string>& species_columns();
/// summary.csv columns.
const std::vector<std::string>& summary_columns();
/// robustness.csv columns.
const std::vector<std::string>& robustness_columns();

/// A CSV header line (no newline).
std::string csv_header(const std::vector<std::string>& columns);

/// A CSV file's text: the header line, then one line per row.
std::string csv_text(const std::vector<std::string>& columns, const std::vector<std::string>& rows);

/// A CSV file as read back: its header's columns and the cells of every line after it.
struct CsvTable {
  /// The header's columns.
  std::vector<std::string> columns;
  /// One entry per line, one cell per column.
  std::vector<std::vector<std::string>> rows;
  /// The index of a column. @throws InputError naming the file when there is none.
  std::size_t column(const std::string& name) const;
  /// The file it came from.
  std::string file;
};

/// Reads a CSV file of morphodev's (plain cells, no quoting).
/// @throws InputError "FILE: line N: ..." when it cannot be read, or a line has another number
/// of cells than the header.
CsvTable read_csv(const std::filesystem::path& file);

/// One generations.csv line (no newline): the generation's statistics, the morphology it was
/// evaluated on (robot defaults for parameters not given), failed and reused evaluations, and
/// its wall-clock seconds (3 decimals).
std::string generation_row(const neat::GenerationStats& stats, const RobotModel& robot,
                           const MorphologyParameters& morphology, int failed, int reused,
                           double wall_seconds);

/// The species.csv lines of the population's current generation: the species its genomes are
/// evaluated in (generation, species id, size).
std::vector<std::string> species_rows(const neat::Population& population);

/// One summary.csv line (no newline).
std::string summary_row(const RunSummary& run);

/// The text of champion.json for a population's best genome.
nlohmann::json champion_json(const neat::Population& population, int run, std::uint64_t seed);

/// Problems of a champion.json document (or a bare genome) against champion.schema.json
/// (genome.schema.json for the genome); empty when it passes.
std::vector<Problem> champion_schema_problems(const nlohmann::json& document,
                                              const std::string& file);

/// What checkpoint.json holds.
struct Checkpoint {
  /// 1-based run number.
  int run = 0;
  /// The run's seed.
  std::uint64_t seed = 0;
  /// Generations done.
  int generation = 0;
  /// generations.csv lines, one per generation done.
  std::vector<std::string> rows;
  /// species.csv lines; nothing in checkpoints older than species.csv.
  std::optional<std::vector<std::string>> species_rows;
  /// Wall-clock seconds of the generations done.
  double wall_seconds = 0.0;
  /// Best fitness of the last generation done.
  double final_best = 0.0;
  /// Best fitness of any generation.
  double best_ever = 0.0;
  /// Its generation.
  int generation_of_best_ever = 0;
  /// neat::Population::checkpoint().
  nlohmann::json population;
  /// FitnessCache::to_json(), when reuse is on.
  std::optional<nlohmann::json> fitness_cache;
};

/// The checkpoint.json document.
nlohmann::json checkpoint_json(const Checkpoint& checkpoint);

/// Problems of a checkpoint.json document against checkpoint.schema.json; empty when it passes.
std::vector<Problem> checkpoint_schema_problems(const nlohmann::json& document,
                                                const std::string& file);

/// Reads a checkpoint document that passed checkpoint_schema_problems().
Checkpoint checkpoint_from_json(const nlohmann::json& document);

/// Reads and checks checkpoint.json.
/// @throws InputError "FILE: /pointer: expected ..." when it does not parse or fails the schema.
Checkpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace morphodev::result_files
