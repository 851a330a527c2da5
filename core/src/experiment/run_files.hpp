#pragma once

/// @file
/// The files of one run folder as a run writes them (the checkpoint with the previous one kept
/// beside it), and the checks `--resume` makes before it touches anything (internal). Names,
/// columns and documents are result_files'.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphodev/errors.hpp"
#include "morphodev/experiment/config.hpp"
#include "morphodev/experiment/result_files.hpp"
#include "morphodev/neat/population.hpp"
#include "morphodev/robot_model.hpp"

namespace morphodev::detail {

/// Writes a checkpoint atomically, first keeping the one it replaces as checkpoint.prev.json.
void write_checkpoint(const std::filesystem::path& folder, const std::string& text);

/// The files of one run folder as the run goes: after every generation its generations.csv
/// line, its species.csv lines, the champion when it changed, then the checkpoint (in that
/// order, each atomically, so a kill leaves at most the generation in flight ahead of the
/// checkpoint).
class RunFolderWriter {
 public:
  /// For run `run` with seed `seed` of an experiment on `robot`, in `folder` (created).
  RunFolderWriter(std::filesystem::path folder, const RobotModel& robot, int run,
                  std::uint64_t seed);

  /// Continues from the folder's checkpoint, when there is one, and returns it.
  /// @throws InputError when it fails its schema or belongs to another run.
  std::optional<result_files::Checkpoint> resume();

  /// Records the species of the generation about to be bred (call before epoch()).
  void add_species(const neat::Population& population);

  /// Records a finished generation and writes the folder's files: `champion_changed` rewrites
  /// champion.json; `fitness_cache` goes into the checkpoint when given.
  void add_generation(const neat::GenerationStats& stats, const MorphologyParameters& morphology,
                      int failed, int reused, double wall_seconds,
                      const neat::Population& population, bool champion_changed,
                      const std::optional<nlohmann::json>& fitness_cache);

  /// Best fitness of the last generation recorded.
  double final_best() const { return state_.final_best; }

 private:
  std::filesystem::path folder_;
  const RobotModel& robot_;
  std::vector<std::string> columns_;
  result_files::Checkpoint state_;
};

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
