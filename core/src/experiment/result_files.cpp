#include "morphodev/experiment/result_files.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "morphodev/io/json_file.hpp"
#include "morphodev/io/json_schema.hpp"
#include "morphodev/io/number_text.hpp"

namespace morphodev::result_files {

std::string run_folder_name(int run) {
  char name[32];
  std::snprintf(name, sizeof(name), "run-%02d", run);
  return name;
}

std::optional<int> run_number(const std::string& folder_name) {
  const std::string prefix = "run-";
  if (folder_name.rfind(prefix, 0) != 0 || folder_name.size() < prefix.size() + 2 ||
      folder_name.size() > prefix.size() + 9) {
    return std::nullopt;
  }
  int run = 0;
  for (std::size_t i = prefix.size(); i < folder_name.size(); ++i) {
    const char c = folder_name[i];
    if (c < '0' || c > '9') return std::nullopt;
    run = run * 10 + (c - '0');
  }
  return run;
}

const std::vector<std::string>& generations_leading_columns() {
  static const std::vector<std::string> columns{
      "generation", "best",    "mean",        "median",       "q25",
      "q75",        "species", "evaluations", "best_neurons", "best_links"};
  return columns;
}

const std::vector<std::string>& generations_trailing_columns() {
  static const std::vector<std::string> columns{"failed_evaluations", "reused_evaluations",
                                                "wall_s"};
  return columns;
}

std::vector<std::string> generations_columns(const RobotModel& robot) {
  std::vector<std::string> columns = generations_leading_columns();
  for (const MorphologyParameterSpec& spec : robot.morphology_parameters()) {
    columns.push_back(spec.name);
  }
  columns.insert(columns.end(), generations_trailing_columns().begin(),
                 generations_trailing_columns().end());
  return columns;
}

const std::vector<std::string>& species_columns() {
  static const std::vector<std::string> columns{"generation", "species_id", "size"};
  return columns;
}

const std::vector<std::string>& summary_columns() {
  static const std::vector<std::string> columns{"run", "seed", "final_best", "best_ever",
                                                "generation_of_best_ever"};
  return columns;
}

const std::vector<std::string>& robustness_columns() {
  static const std::vector<std::string> columns{"condition", "run",     "perturbation",
                                                "amount",    "fitness", "normalised"};
  return columns;
}

std::string csv_header(const std::vector<std::string>& columns) {
  std::string header;
  for (const std::string& column : columns) header += (header.empty() ? "" : ",") + column;
  return header;
}

std::string csv_text(const std::vector<std::string>& columns,
                     const std::vector<std::string>& rows) {
  std::string text = csv_header(columns) + "\n";
  for (const std::string& row : rows) text += row + "\n";
  return text;
}

namespace {

std::vector<std::string> split_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (std::size_t comma; (comma = line.find(',', start)) != std::string::npos; start = comma + 1) {
    cells.push_back(line.substr(start, comma - start));
  }
  cells.push_back(line.substr(start));
  return cells;
}

}  // namespace

std::size_t CsvTable::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i] == name) return i;
  }
  throw InputError(file, "line 1", "expected a column " + name);
}

CsvTable read_csv(const std::filesystem::path& file) {
  CsvTable table;
  table.file = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(table.file, "", "cannot read the file");
  std::string line;
  if (!std::getline(in, line)) throw InputError(table.file, "line 1", "expected the header");
  table.columns = split_cells(line);
  for (std::size_t number = 2; std::getline(in, line); ++number) {
    table.rows.push_back(split_cells(line));
    if (table.rows.back().size() != table.columns.size()) {
      throw InputError(table.file, "line " + std::to_string(number),
                       "expected " + std::to_string(table.columns.size()) + " cells, got " +
                           std::to_string(table.rows.back().size()));
    }
  }
  return table;
}

std::string generation_row(const neat::GenerationStats& stats, const RobotModel& robot,
                           const MorphologyParameters& morphology, int failed, int reused,
                           double wall_seconds) {
  std::ostringstream row;
  row << stats.generation << ',' << format_double(stats.best) << ',' << format_double(stats.mean)
      << ',' << format_double(stats.median) << ',' << format_double(stats.q25) << ','
      << format_double(stats.q75) << ',' << stats.species << ',' << stats.evaluations << ','
      << stats.best_neurons << ',' << stats.best_links;
  for (const MorphologyParameterSpec& spec : robot.morphology_parameters()) {
    const auto it = morphology.find(spec.name);
    row << ',' << format_double(it == morphology.end() ? spec.default_value : it->second);
  }
  char wall_text[32];
  std::snprintf(wall_text, sizeof(wall_text), "%.3f", wall_seconds);
  row << ',' << failed << ',' << reused << ',' << wall_text;
  return row.str();
}

std::vector<std::string> species_rows(const neat::Population& population) {
  std::vector<std::string> rows;
  for (const neat::Species& species : population.species()) {
    rows.push_back(std::to_string(population.generation()) + ',' + std::to_string(species.id) +
                   ',' + std::to_string(species.members.size()));
  }
  return rows;
}

std::string summary_row(const RunSummary& run) {
  return std::to_string(run.run) + "," + std::to_string(run.seed) + "," +
         format_double(run.final_best) + "," + format_double(run.best_ever) + "," +
         std::to_string(run.generation_of_best_ever);
}

nlohmann::json champion_json(const neat::Population& population, int run, std::uint64_t seed) {
  return nlohmann::json{{"fitness", population.best_ever_fitness()},
                        {"generation", population.best_ever_generation()},
                        {"run", run},
                        {"seed", seed},
                        {"genome", population.best_ever().to_json()}};
}

std::vector<Problem> champion_schema_problems(const nlohmann::json& document,
                                              const std::string& file) {
  const bool wrapped = document.is_object() && document.contains("genome");
  if (wrapped) {
    std::vector<Problem> problems =
        validate_json(document, builtin_schema("champion.schema.json"), file);
    if (!problems.empty() || !document["genome"].is_object()) return problems;
  }
  return validate_json(wrapped ? document["genome"] : document,
                       builtin_schema("genome.schema.json"), file, wrapped ? "/genome" : "");
}

nlohmann::json checkpoint_json(const Checkpoint& checkpoint) {
  nlohmann::json document{{"format", kCheckpointFormat},
                          {"run", checkpoint.run},
                          {"seed", checkpoint.seed},
                          {"generation", checkpoint.generation},
                          {"rows", checkpoint.rows},
                          {"wall_seconds", checkpoint.wall_seconds},
                          {"final_best", checkpoint.final_best},
                          {"best_ever", checkpoint.best_ever},
                          {"generation_of_best_ever", checkpoint.generation_of_best_ever},
                          {"population", checkpoint.population}};
  if (checkpoint.species_rows) document["species_rows"] = *checkpoint.species_rows;
  if (checkpoint.fitness_cache) document["fitness_cache"] = *checkpoint.fitness_cache;
  return document;
}

std::vector<Problem> checkpoint_schema_problems(const nlohmann::json& document,
                                                const std::string& file) {
  return validate_json(document, builtin_schema("checkpoint.schema.json"), file);
}

Checkpoint checkpoint_from_json(const nlohmann::json& document) {
  Checkpoint checkpoint;
  checkpoint.run = document.at("run").get<int>();
  checkpoint.seed = document.at("seed").get<std::uint64_t>();
  checkpoint.generation = document.at("generation").get<int>();
  checkpoint.rows = document.at("rows").get<std::vector<std::string>>();
  if (document.contains("species_rows")) {
    checkpoint.species_rows = document["species_rows"].get<std::vector<std::string>>();
  }
  checkpoint.wall_seconds = document.at("wall_seconds").get<double>();
  checkpoint.final_best = document.at("final_best").get<double>();
  checkpoint.best_ever = document.at("best_ever").get<double>();
  checkpoint.generation_of_best_ever = document.at("generation_of_best_ever").get<int>();
  checkpoint.population = document.at("population");
  if (document.contains("fitness_cache")) checkpoint.fitness_cache = document["fitness_cache"];
  return checkpoint;
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  const nlohmann::json document = read_json_file(file);
  std::vector<Problem> problems = checkpoint_schema_problems(document, file.string());
  if (!problems.empty()) throw InputError(std::move(problems));
  return checkpoint_from_json(document);
}

}  // namespace morphodev::result_files
