#include <catch2/catch.hpp>

#include <fstream>

#include "morphodev/errors.hpp"
#include "morphodev/experiment/result_files.hpp"
#include "morphodev/experiment/results.hpp"
#include "morphodev/experiment/runner.hpp"
#include "morphodev/io/json_file.hpp"
#include "test_support.hpp"

using namespace morphodev;
using namespace morphodev::testing;
namespace fs = std::filesystem;
namespace rf = morphodev::result_files;

namespace {

/// The first line of a file.
std::string first_line(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);
  return line;
}

/// The problems' texts, one per line.
std::string texts(const std::vector<Problem>& problems) {
  std::string text;
  for (const Problem& p : problems) text += p.to_string() + "\n";
  return text;
}

/// A checkpoint written before species.csv and the fitness cache existed.
fs::path older_checkpoint() {
  return fs::path(MORPHODEV_SOURCE_DIR) / "tests" / "fuzz" / "seeds" / "checkpoint" /
         "tiny_run1_generation2.json";
}

}  // namespace

TEST_CASE("result files: run folders are run-NN and only those names are runs") {
  CHECK(rf::run_folder_name(1) == "run-01");
  CHECK(rf::run_folder_name(12) == "run-12");
  CHECK(rf::run_folder_name(123) == "run-123");
  CHECK(rf::run_number("run-07") == 7);
  CHECK(rf::run_number("run-123") == 123);
  CHECK_FALSE(rf::run_number("run-7"));
  CHECK_FALSE(rf::run_number("run-0x"));
  CHECK_FALSE(rf::run_number("run-01.old"));
  CHECK_FALSE(rf::run_number("runs-01"));
  for (int run : {1, 9, 10, 99, 100}) CHECK(rf::run_number(rf::run_folder_name(run)) == run);
}

TEST_CASE("result files: a run writes the stated columns in every CSV file") {
  const fs::path out = tiny_run("result-files-1");
  const ExperimentConfig config = test_experiment("tiny.json");
  const std::vector<std::string> columns = rf::generations_columns(*config.robot);
  CHECK(columns.front() == "generation");
  CHECK(columns.back() == "wall_s");
  CHECK(std::find(columns.begin(), columns.end(), "leg_extension") != columns.end());
  CHECK(columns.size() == rf::generations_leading_columns().size() +
                              config.robot->morphology_parameters().size() +
                              rf::generations_trailing_columns().size());
  CHECK(first_line(out / "run-01" / rf::kGenerationsFile) == rf::csv_header(columns));
  CHECK(first_line(out / "run-01" / rf::kSpeciesFile) == rf::csv_header(rf::species_columns()));
  CHECK(first_line(out / rf::kSummaryFile) == rf::csv_header(rf::summary_columns()));
  const rf::CsvTable table = rf::read_csv(out / "run-01" / rf::kGenerationsFile);
  CHECK(table.columns == columns);
  REQUIRE(table.rows.size() == static_cast<size_t>(config.generations));
  CHECK(table.rows[3][table.column("generation")] == "3");
  CHECK(table.rows[3][table.column("leg_extension")] == "0.075");
  CHECK_THROWS_AS(table.column("nothing"), InputError);
}

TEST_CASE("result files: a CSV line with a missing cell is refused with its line number") {
  const fs::path file = fresh_folder("result-files-csv") / "generations.csv";
  std::ofstream(file) << "generation,best\n0,1.5\n1\n";
  try {
    rf::read_csv(file);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == file.string() + ": line 3: expected 2 cells, got 1");
  }
}

TEST_CASE("result files: the checkpoint a run writes passes its schema and reads back whole") {
  const fs::path file = tiny_run("result-files-2") / "run-01" / rf::kCheckpointFile;
  const nlohmann::json document = read_json_file(file);
  CHECK(rf::checkpoint_schema_problems(document, file.string()).empty());
  const rf::Checkpoint checkpoint = rf::read_checkpoint(file);
  CHECK(checkpoint.run == 1);
  CHECK(checkpoint.seed == run_seed(11, "tiny", 1));
  CHECK(checkpoint.generation == 4);
  CHECK(checkpoint.rows.size() == 4);
  REQUIRE(checkpoint.species_rows);
  CHECK(checkpoint.fitness_cache);
  CHECK(rf::checkpoint_json(checkpoint) == document);
}

TEST_CASE("result files: a checkpoint older than species.csv and the cache still reads") {
  const rf::Checkpoint checkpoint = rf::read_checkpoint(older_checkpoint());
  CHECK(checkpoint.generation == 2);
  CHECK_FALSE(checkpoint.species_rows);
  CHECK_FALSE(checkpoint.fitness_cache);
  CHECK(rf::checkpoint_json(checkpoint) == read_json_file(older_checkpoint()));
}

TEST_CASE("result files: a damaged checkpoint is refused with file, pointer and expectation") {
  nlohmann::json document = read_json_file(older_checkpoint());
  document["wall_seconds"] = "long";
  document.erase("rows");
  document["extra"] = 1;
  const std::string problems = texts(rf::checkpoint_schema_problems(document, "c.json"));
  CHECK(problems.find("c.json: /wall_seconds: expected a number, got a string") !=
        std::string::npos);
  CHECK(problems.find("c.json: /: missing required key \"rows\"") != std::string::npos);
  CHECK(problems.find("c.json: /extra: unknown key \"extra\"") != std::string::npos);
  document = read_json_file(older_checkpoint());
  document["format"] = "morphodev-checkpoint-0";
  CHECK(texts(rf::checkpoint_schema_problems(document, "c.json")) ==
        "c.json: /format: expected \"morphodev-checkpoint-1\"\n");
  const fs::path file = fresh_folder("result-files-checkpoint") / "checkpoint.json";
  std::ofstream(file) << document.dump();
  CHECK_THROWS_AS(rf::read_checkpoint(file), InputError);
}

TEST_CASE("result files: champion files are checked against their schema when read") {
  const fs::path out = tiny_run("result-files-3");
  const nlohmann::json champion = read_json_file(out / "run-01" / rf::kChampionFile);
  CHECK(rf::champion_schema_problems(champion, "c.json").empty());
  CHECK(rf::champion_schema_problems(champion["genome"], "g.json").empty());
  nlohmann::json bad = champion;
  bad["generation"] = 1.5;
  bad["genome"]["links"][0]["weight"] = "heavy";
  CHECK(texts(rf::champion_schema_problems(bad, "c.json")) ==
        "c.json: /generation: expected an integer, got a number\n");
  bad["generation"] = 1;
  CHECK(texts(rf::champion_schema_problems(bad, "c.json")) ==
        "c.json: /genome/links/0/weight: expected a number, got a string\n");
  const fs::path file = fresh_folder("result-files-champion") / "champion.json";
  nlohmann::json unknown = champion;
  unknown["fitnes"] = 1.0;
  std::ofstream(file) << unknown.dump();
  try {
    read_champion(file);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).rfind(file.string() + ": /fitnes: unknown key \"fitnes\"", 0) == 0);
  }
}
