#include "run_files.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>

#include "morphodev/experiment/results.hpp"
#include "morphodev/io/atomic_file.hpp"
#include "morphodev/io/json_file.hpp"
#include "morphodev/io/json_schema.hpp"

namespace morphodev::detail {

namespace fs = std::filesystem;

namespace {

using result_files::kChampionFile;
using result_files::kCheckpointFile;
using result_files::kGenerationsFile;
using result_files::kPreviousCheckpointFile;
using result_files::kSpeciesFile;

/// The lines of a text file (without their newlines); false when it cannot be read.
bool read_lines(const fs::path& file, std::vector<std::string>* lines, bool* ends_with_newline) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  *ends_with_newline = text.empty() || text.back() == '\n';
  std::istringstream lines_in(text);
  std::string line;
  while (std::getline(lines_in, line)) lines->push_back(line);
  return true;
}

bool starts_with_generation(const std::string& row, std::size_t generation) {
  const std::string prefix = std::to_string(generation) + ",";
  return row.compare(0, prefix.size(), prefix) == 0;
}

/// The checkpoint's rows when it passed check_checkpoint.
std::vector<std::string> rows_of(const nlohmann::json& checkpoint) {
  return checkpoint.at("rows").get<std::vector<std::string>>();
}

/// The checkpoint's species.csv rows (none in checkpoints older than species.csv).
std::vector<std::string> species_rows_of(const nlohmann::json& checkpoint) {
  return checkpoint.value("species_rows", std::vector<std::string>{});
}

/// The problem of a csv file written from the checkpoint's `rows` ("generation,..." header,
/// then the rows; `what` names them), or nothing when it is whole. A kill between the csv and
/// the checkpoint leaves up to `max_extra` rows of the generation in flight (`generation`)
/// after them: the run writes them again.
std::optional<Problem> check_csv(const fs::path& file, const std::string& what,
                                 const std::vector<std::string>& rows, std::size_t generation,
                                 std::size_t max_extra, const std::string& checkpoint_name) {
  std::vector<std::string> lines;
  bool newline = true;
  const std::string name = file.string();
  if (!read_lines(file, &lines, &newline)) {
    if (rows.empty()) return std::nullopt;
    return Problem{name, "", "missing; its checkpoint has " + std::to_string(rows.size()) + " " +
                                 what + " (rewrite it with --recover)"};
  }
  if (!newline) return Problem{name, "", "the last line is cut short (rewrite it with --recover)"};
  if (lines.empty() || lines[0].rfind("generation,", 0) != 0) {
    return Problem{name, "", "line 1: expected the header (rewrite it with --recover)"};
  }
  const std::size_t found = lines.size() - 1;
  bool extra_ok = found >= rows.size() && found - rows.size() <= max_extra;
  for (std::size_t i = rows.size() + 1; extra_ok && i < lines.size(); ++i) {
    extra_ok = starts_with_generation(lines[i], generation);
  }
  if (!extra_ok) {
    return Problem{name, "", std::to_string(found) + " " + what + ", but " + checkpoint_name +
                                 " has " + std::to_string(rows.size()) +
                                 " (rewrite it with --recover)"};
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (lines[i + 1] != rows[i]) {
      return Problem{name, "", "line " + std::to_string(i + 2) +
                                   " differs from the checkpoint's row (rewrite it with --recover)"};
    }
  }
  return std::nullopt;
}

}  // namespace

void write_checkpoint(const fs::path& folder, const std::string& text) {
  const fs::path current = folder / kCheckpointFile;
  const fs::path previous = folder / kPreviousCheckpointFile;
  if (fs::exists(current)) {
    // A hard link keeps the old checkpoint under the second name without copying it; the
    // rename makes the switch atomic. Where links are not supported, copy.
    fs::path temp = previous;
    temp += ".tmp." + std::to_string(::getpid());
    fs::remove(temp);
    std::error_code ec;
    fs::create_hard_link(current, temp, ec);
    if (ec) fs::copy_file(current, temp, fs::copy_options::overwrite_existing);
    fs::rename(temp, previous);
  }
  write_file_atomically(current, text);
}

RunFolderWriter::RunFolderWriter(fs::path folder, const RobotModel& robot, int run,
                                 std::uint64_t seed)
    : folder_(std::move(folder)),
      robot_(robot),
      columns_(result_files::generations_columns(robot)) {
  fs::create_directories(folder_);
  state_.run = run;
  state_.seed = seed;
  state_.species_rows.emplace();
}

std::optional<result_files::Checkpoint> RunFolderWriter::resume() {
  const fs::path file = folder_ / kCheckpointFile;
  if (!fs::exists(file)) return std::nullopt;
  result_files::Checkpoint checkpoint = result_files::read_checkpoint(file);
  if (checkpoint.seed != state_.seed) {
    throw InputError(file.string(), "/format",
                     "not a checkpoint of this experiment's run " + std::to_string(state_.run));
  }
  const int run = state_.run;
  state_ = checkpoint;
  state_.run = run;
  if (!state_.species_rows) state_.species_rows.emplace();  // older checkpoints had none
  state_.population = nullptr;
  state_.fitness_cache.reset();
  return checkpoint;
}

void RunFolderWriter::add_species(const neat::Population& population) {
  const std::vector<std::string> rows = result_files::species_rows(population);
  state_.species_rows->insert(state_.species_rows->end(), rows.begin(), rows.end());
}

void RunFolderWriter::add_generation(const neat::GenerationStats& stats,
                                     const MorphologyParameters& morphology, int failed, int reused,
                                     double wall_seconds, const neat::Population& population,
                                     bool champion_changed,
                                     const std::optional<nlohmann::json>& fitness_cache) {
  state_.rows.push_back(
      result_files::generation_row(stats, robot_, morphology, failed, reused, wall_seconds));
  state_.wall_seconds += wall_seconds;
  state_.final_best = stats.best;
  state_.generation = population.generation();
  state_.best_ever = population.best_ever_fitness();
  state_.generation_of_best_ever = population.best_ever_generation();
  write_file_atomically(folder_ / kGenerationsFile, result_files::csv_text(columns_, state_.rows));
  write_file_atomically(
      folder_ / kSpeciesFile,
      result_files::csv_text(result_files::species_columns(), *state_.species_rows));
  if (champion_changed) {
    write_file_atomically(
        folder_ / kChampionFile,
        result_files::champion_json(population, state_.run, state_.seed).dump(2) + "\n");
  }
  state_.population = population.checkpoint();
  state_.fitness_cache = fitness_cache;
  write_checkpoint(folder_, result_files::checkpoint_json(state_).dump());
  state_.population = nullptr;  // not kept between generations
}

std::vector<Problem> check_checkpoint(const fs::path& file, const RunIdentity& identity) {
  const std::string name = file.string();
  nlohmann::json checkpoint;
  try {
    checkpoint = read_json_file(file);
  } catch (const InputError& e) {
    return e.problems();
  }
  std::vector<Problem> problems = result_files::checkpoint_schema_problems(checkpoint, name);
  if (!problems.empty()) return problems;
  auto problem = [&](const std::string& pointer, const std::string& message) {
    problems.push_back({name, pointer, message});
  };
  if (checkpoint["run"] != identity.run) {
    problem("/run", "expected run " + std::to_string(identity.run) + " (the folder's)");
  }
  if (checkpoint["seed"] != identity.seed) {
    problem("/seed", "expected seed " + std::to_string(identity.seed) + " (this experiment's run " +
                         std::to_string(identity.run) + ")");
  }
  const long long generation = checkpoint["generation"].get<long long>();
  if (generation > identity.generations) {
    problem("/generation",
            "expected a generation between 0 and " + std::to_string(identity.generations));
    return problems;
  }
  const nlohmann::json& rows = checkpoint["rows"];
  if (rows.size() != static_cast<std::size_t>(generation)) {
    problem("/rows", "expected " + std::to_string(generation) + " rows (one per generation done)");
  } else {
    for (std::size_t i = 0; i < rows.size(); ++i) {
      if (!starts_with_generation(rows[i].get<std::string>(), i)) {
        problem(append_pointer("/rows", i),
                "expected the text of generation " + std::to_string(i) + "'s row");
      }
    }
  }
  try {
    neat::Population::restore(checkpoint["population"], name);
  } catch (const InputError& e) {
    for (const Problem& p : e.problems()) problem("/population" + p.pointer, p.message);
  } catch (const std::exception& e) {
    problem("/population", e.what());
  }
  return problems;
}

std::vector<Problem> check_run_folder(const fs::path& folder, const RunIdentity& identity) {
  const fs::path checkpoint_file = folder / kCheckpointFile;
  const fs::path csv_file = folder / kGenerationsFile;
  const fs::path champion_file = folder / kChampionFile;
  if (!fs::exists(checkpoint_file)) {
    std::vector<std::string> lines;
    bool newline = true;
    read_lines(csv_file, &lines, &newline);
    const std::size_t csv_rows = lines.empty() ? 0 : lines.size() - 1;
    // A kill before the first checkpoint leaves at most one row; the run starts over.
    if (csv_rows > 1) {
      return {{csv_file.string(), "",
               std::to_string(csv_rows) + " generation rows but no " +
                   std::string(kCheckpointFile) + " beside it (recover with --recover)"}};
    }
    return {};
  }
  std::vector<Problem> problems = check_checkpoint(checkpoint_file, identity);
  if (!problems.empty()) {
    problems.back().message += " (recover from " + std::string(kPreviousCheckpointFile) +
                               " with --recover)";
    return problems;
  }
  const nlohmann::json checkpoint = read_json_file(checkpoint_file);
  const std::vector<std::string> rows = rows_of(checkpoint);
  const std::string checkpoint_name = checkpoint_file.filename().string();
  // One generation row more, or more species rows of that generation, is the generation
  // written just before a kill; the run writes it again.
  if (auto found = check_csv(csv_file, "generation rows", rows, rows.size(), 1, checkpoint_name)) {
    problems.push_back(*found);
  }
  if (checkpoint.contains("species_rows")) {  // older checkpoints did not keep them
    if (auto found = check_csv(folder / kSpeciesFile, "species rows", species_rows_of(checkpoint),
                               rows.size(), std::numeric_limits<std::size_t>::max(),
                               checkpoint_name)) {
      problems.push_back(*found);
    }
  }
  if (!rows.empty()) {
    const std::string champion = champion_file.string();
    if (!fs::exists(champion_file)) {
      problems.push_back({champion, "", "missing; the checkpoint has a champion (rewrite it with "
                                        "--recover)"});
    } else {
      try {
        const Champion found = read_champion(champion_file);
        const bool checkpoint_best =
            found.generation == checkpoint["generation_of_best_ever"].get<int>() &&
            found.fitness == checkpoint["best_ever"].get<double>();
        // A champion of the generation written just before a kill is also whole.
        const bool in_flight = found.generation == static_cast<int>(rows.size());
        if (!checkpoint_best && !in_flight) {
          problems.push_back({champion, "/fitness",
                              "not the checkpoint's best (fitness " +
                                  nlohmann::json(checkpoint["best_ever"]).dump() +
                                  " of generation " +
                                  checkpoint["generation_of_best_ever"].dump() +
                                  "); rewrite it with --recover"});
        }
      } catch (const InputError& e) {
        for (Problem p : e.problems()) {
          p.message += " (rewrite it with --recover)";
          problems.push_back(p);
        }
      }
    }
  }
  return problems;
}

std::vector<std::string> recover_run_folder(const fs::path& folder, const RunIdentity& identity,
                                            const RobotModel& robot) {
  std::vector<std::string> actions;
  if (check_run_folder(folder, identity).empty()) return actions;
  const fs::path checkpoint_file = folder / kCheckpointFile;
  const fs::path previous_file = folder / kPreviousCheckpointFile;
  auto keep_damaged = [&](const fs::path& file) {
    if (!fs::exists(file)) return;
    fs::path damaged = file;
    damaged += ".damaged";
    fs::rename(file, damaged);
    actions.push_back("kept " + file.string() + " as " + damaged.filename().string());
  };
  if (fs::exists(checkpoint_file) && !check_checkpoint(checkpoint_file, identity).empty()) {
    keep_damaged(checkpoint_file);
    if (fs::exists(previous_file) && check_checkpoint(previous_file, identity).empty()) {
      fs::copy_file(previous_file, checkpoint_file);
      actions.push_back("took " + previous_file.string() + " (one generation earlier)");
    }
  }
  if (!fs::exists(checkpoint_file)) {
    for (const char* name : {kGenerationsFile, kSpeciesFile, kChampionFile}) {
      keep_damaged(folder / name);
    }
    actions.push_back(folder.string() + ": no whole checkpoint; the run starts over");
    return actions;
  }
  const nlohmann::json checkpoint = read_json_file(checkpoint_file);
  write_file_atomically(
      folder / kGenerationsFile,
      result_files::csv_text(result_files::generations_columns(robot), rows_of(checkpoint)));
  actions.push_back("rewrote " + (folder / kGenerationsFile).string() + " from the checkpoint");
  if (checkpoint.contains("species_rows")) {
    write_file_atomically(
        folder / kSpeciesFile,
        result_files::csv_text(result_files::species_columns(), species_rows_of(checkpoint)));
    actions.push_back("rewrote " + (folder / kSpeciesFile).string() + " from the checkpoint");
  }
  if (checkpoint["generation"].get<int>() > 0) {
    const neat::Population population = neat::Population::restore(checkpoint["population"]);
    write_file_atomically(
        folder / kChampionFile,
        result_files::champion_json(population, identity.run, identity.seed).dump(2) + "\n");
    actions.push_back("rewrote " + (folder / kChampionFile).string() + " from the checkpoint");
  }
  return actions;
}

}  // namespace morphodev::detail
