#include <catch2/catch.hpp>

#include <map>
#include <set>
#include <sstream>
#include <vector>
#include <string>

#include "morphodev/experiment/runner.hpp"
#include "morphodev/io/json_file.hpp"
#include "morphodev/neat/rng.hpp"
#include "morphodev/neat/seeds.hpp"
#include "test_support.hpp"

using namespace morphodev;
using namespace morphodev::testing;
namespace fs = std::filesystem;

namespace {

RunOptions quiet_options(const fs::path& out, int threads) {
  RunOptions options;
  options.out = out;
  options.threads = threads;
  options.progress = false;
  return options;
}

void require_same_results(const fs::path& a, const fs::path& b, int runs) {
  REQUIRE(read_text(a / "summary.csv") == read_text(b / "summary.csv"));
  for (int run = 1; run <= runs; ++run) {
    const std::string name = "run-0" + std::to_string(run);
    REQUIRE(generations_without_wall_time(a / name / "generations.csv") ==
            generations_without_wall_time(b / name / "generations.csv"));
    REQUIRE(read_text(a / name / "champion.json") == read_text(b / name / "champion.json"));
    REQUIRE(read_text(a / name / "species.csv") == read_text(b / name / "species.csv"));
  }
}

}  // namespace

TEST_CASE("a run writes the results layout of docs/user-guide.md#results") {
  const ExperimentConfig config = test_experiment("tiny.json");
  const fs::path out = fresh_folder("layout");
  const ExperimentSummary summary = run_experiment(config, build_plugins(), quiet_options(out, 2));
  REQUIRE(summary.runs.size() == 2);
  const nlohmann::json resolved = read_json_file(out / "experiment.json");
  CHECK(resolved.at("physics").at("version").is_string());
  CHECK(resolved.at("morphodev_version").is_string());
  const std::string generations = read_text(out / "run-01" / "generations.csv");
  CHECK(generations.rfind("generation,best,mean,median,q25,q75,species,evaluations,", 0) == 0);
  CHECK(generations.find("leg_extension") != std::string::npos);
  // Header plus one row per generation.
  CHECK(std::count(generations.begin(), generations.end(), '\n') == 1 + config.generations);
  const nlohmann::json champion = read_json_file(out / "run-02" / "champion.json");
  CHECK(champion.at("fitness").get<double>() == summary.runs[1].best_ever);
  CHECK(fs::exists(out / "run-01" / "checkpoint.json"));
}

TEST_CASE("species.csv holds every generation's species sizes") {
  const ExperimentConfig config = test_experiment("tiny.json");
  const fs::path out = fresh_folder("species");
  run_experiment(config, build_plugins(), quiet_options(out, 2));
  std::istringstream species(read_text(out / "run-01" / "species.csv"));
  std::string line;
  std::getline(species, line);
  CHECK(line == "generation,species_id,size");
  std::map<int, int> members;
  std::map<int, int> count;
  while (std::getline(species, line)) {
    int generation = 0, id = 0, size = 0;
    char c1 = 0, c2 = 0;
    std::istringstream row(line);
    row >> generation >> c1 >> id >> c2 >> size;
    REQUIRE((row && c1 == ',' && c2 == ','));
    CHECK(size > 0);
    members[generation] += size;
    count[generation] += 1;
  }
  REQUIRE(static_cast<int>(members.size()) == config.generations);
  for (const auto& [generation, total] : members) {
    CHECK(total == config.neat.population_size);
  }
  // The species column of generations.csv counts the same species.
  std::istringstream generations(read_text(out / "run-01" / "generations.csv"));
  std::getline(generations, line);
  for (int g = 0; std::getline(generations, line); ++g) {
    std::vector<std::string> cells;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    REQUIRE(cells.size() > 6);
    CHECK(std::stoi(cells[6]) == count[g]);
  }
}

TEST_CASE("the same seed gives identical results with one thread or two") {
  const ExperimentConfig config = test_experiment("tiny.json");
  const fs::path one = fresh_folder("threads-1");
  const fs::path two = fresh_folder("threads-2");
  run_experiment(config, build_plugins(), quiet_options(one, 1));
  run_experiment(config, build_plugins(), quiet_options(two, 2));
  require_same_results(one, two, config.runs);
}

TEST_CASE("different seeds give different runs") {
  const ExperimentConfig config = test_experiment("tiny.json");
  const fs::path out = fresh_folder("seeds");
  const ExperimentSummary summary = run_experiment(config, build_plugins(), quiet_options(out, 2));
  REQUIRE(summary.runs.size() == 2);
  CHECK(summary.runs[0].seed != summary.runs[1].seed);
  CHECK(read_text(out / "run-01" / "champion.json") != read_text(out / "run-02" / "champion.json"));
}

TEST_CASE("a stopped run resumed from its checkpoint ends as an uninterrupted one") {
  const ExperimentConfig config = test_experiment("tiny.json");
  const fs::path clean = fresh_folder("resume-clean");
  const fs::path resumed = fresh_folder("resume-stopped");
  run_experiment(config, build_plugins(), quiet_options(clean, 2));
  RunOptions stopping = quiet_options(resumed, 2);
  stopping.stop_after_generations = 1;
  run_experiment(config, build_plugins(), stopping);
  RunOptions resuming = quiet_options(resumed, 1);
  resuming.resume = true;
  resuming.stop_after_generations = 2;
  run_experiment(config, build_plugins(), resuming);
  resuming.stop_after_generations.reset();
  run_experiment(config, build_plugins(), resuming);
  require_same_results(clean, resumed, config.runs);
}

TEST_CASE("an existing output folder is refused without resume or force") {
  const ExperimentConfig config = test_experiment("tiny.json");
  const fs::path out = fresh_folder("refuse");
  RunOptions options = quiet_options(out, 2);
  options.runs = 1;
  run_experiment(config, build_plugins(), options);
  CHECK_THROWS_AS(run_experiment(config, build_plugins(), options), InputError);
  options.force = true;
  CHECK_NOTHROW(run_experiment(config, build_plugins(), options));
}

TEST_CASE("resume refuses a folder made by a different experiment") {
  ExperimentConfig config = test_experiment("tiny.json");
  const fs::path out = fresh_folder("resume-other");
  RunOptions options = quiet_options(out, 2);
  options.runs = 1;
  run_experiment(config, build_plugins(), options);
  config.seed += 1;
  options.resume = true;
  CHECK_THROWS_AS(run_experiment(config, build_plugins(), options), InputError);
}

TEST_CASE("only-run runs one run and the summary lists the finished ones") {
  const ExperimentConfig config = test_experiment("tiny.json");
  const fs::path out = fresh_folder("only-run");
  RunOptions options = quiet_options(out, 2);
  options.only_run = 2;
  const ExperimentSummary summary = run_experiment(config, build_plugins(), options);
  REQUIRE(summary.runs.size() == 1);
  CHECK(summary.runs[0].run == 2);
  CHECK_FALSE(fs::exists(out / "run-01"));
  CHECK(fs::exists(out / "run-02" / "champion.json"));
}

TEST_CASE("run seeds are distinct per run and per condition, and stable") {
  CHECK(run_seed(1, "nodev", 1) != run_seed(1, "nodev", 2));
  CHECK(run_seed(1, "nodev", 1) != run_seed(2, "nodev", 1));
  CHECK(run_seed(1, "nodev", 1) == run_seed(1, "nodev", 1));
  // Conditions of one suite share the suite's seed but not their runs' seeds.
  std::set<std::uint64_t> seeds;
  for (const char* name : {"nodev", "growth_20", "growth_60", "mr_60", "mr_120"}) {
    for (int run = 1; run <= 20; ++run) seeds.insert(run_seed(2020, name, run));
  }
  CHECK(seeds.size() == 100);
  // The documented rule, spelt out with splitmix64 and FNV-1a.
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : std::string("mr_60")) h = (h ^ c) * 0x100000001b3ULL;
  std::uint64_t state = 2020 + 0x9e3779b97f4a7c15ULL * (h - 1);
  std::uint64_t experiment_seed = morphodev::neat::splitmix64(state);
  state = experiment_seed + 0x9e3779b97f4a7c15ULL * 2;
  CHECK(run_seed(2020, "mr_60", 3) == morphodev::neat::splitmix64(state));
}
