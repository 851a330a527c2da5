#pragma once

/// @file
/// The files of one run folder: names, the generations.csv header, the champion, the
/// checkpoint (with the previous one kept beside it), and the checks `--resume` makes before
/// it touches anything (internal).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphodev/errors.hpp"
#include "morphodev/experiment/config.hpp"
#include "morphodev/neat/population.hpp"
#include "morphodev/robot_model.hpp"

namespace morphodev::detail {

/// The checkpoint of a run folder.
inline constexpr const char* kCheckpointFile = "checkpoint.json";
/// The checkpoint of the generation before, kept for recovery.
inline constexpr const char* kPreviousCheckpointFile = "checkpoint.prev.json";
/// Written in every checkpoint's "format".
inline constexpr const char* kCheckpointFormat = "morphodev-checkpoint-1";
/// The species of every generation (the checkpoint's "species_rows").
inline constexpr const char* kSpeciesFile = "species.csv";
/// The first line of species.csv.
inline constexpr const char* kSpeciesHeader = "generation,species_id,size";

/// "run-NN".
std::string run_folder_name(int run);

/// The first line of generations.csv.
std::string generations_header(const RobotModel& robot);

/// The text of champion.json for a population's best genome.
nlohmann::json champion_json(const neat::Population& population, int run, std::uint64_t seed);

/// Writes a checkpoint atomically, first keeping the one it replaces as checkpoint.prev.json.
void write_checkpoint(const std::filesystem::path& folder, const std::string& text);

/// What `--resume` needs to know about one run of the experiment.
struct RunIdentity {
  /// 1-based run number.
  int run = 0;
  /// Its seed.
  std::uint64_t seed = 0;
  /// The experiment's generations.
  int generations = 0;
};

/// Problems of one run folder that make it unsafe to resume: a checkpoint that does not parse
/// or does not belong to this run, a generations.csv or species.csv shorter or longer than its
/// checkpoint or with different rows, a champion.json missing or not the checkpoint's best. A
/// folder left by
/// a kill (no checkpoint yet, or one generation written past the checkpoint) has none.
std::vector<Problem> check_run_folder(const std::filesystem::path& folder,
                                      const RunIdentity& identity);

/// Problems of one checkpoint file alone (parse, format, run, seed, rows, population).
std::vector<Problem> check_checkpoint(const std::filesystem::path& file,
                                      const RunIdentity& identity);

/// Repairs a damaged run folder for `--recover`: takes checkpoint.prev.json when the
/// checkpoint is damaged (or starts the run over when both are, keeping the damaged files as
/// *.damaged), then rewrites generations.csv, species.csv and champion.json from the
/// checkpoint. Returns
/// what it did, one line per action.
std::vector<std::string> recover_run_folder(const std::filesystem::path& folder,
                                            const RunIdentity& identity,
                                            const RobotModel& robot);

}  // namespace morphodev::detail
