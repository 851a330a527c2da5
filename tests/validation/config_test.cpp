#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "morphodev/experiment/config.hpp"
#include "morphodev/io/json_file.hpp"
#include "validation_support.hpp"

namespace fs = std::filesystem;
using morphodev::ExperimentConfig;
using morphodev::FileKind;
using morphodev::InputError;
using morphodev::SuiteConfig;
using nlohmann::json;
using validation_test::plugins;
using validation_test::valid;

namespace {

bool has_pointer(const std::vector<morphodev::Problem>& problems, const std::string& pointer) {
  for (const auto& p : problems) {
    if (p.pointer == pointer) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("an experiment gets every default filled") {
  const ExperimentConfig config =
      morphodev::load_experiment(valid() / "experiment.json", plugins());
  CHECK(config.name == "valid_experiment");
  CHECK(config.seed == 3);
  CHECK(config.controller.control_period == Approx(0.1));
  CHECK(config.controller.activations_per_step == 2);
  CHECK(config.controller.output_mapping == "joint_range");
  CHECK(config.evaluation.duration == Approx(0.5));
  CHECK(config.evaluation.fitness_floor == Approx(0.0));
  CHECK(config.output == fs::path("results") / "valid_experiment");
  CHECK(config.robot_file.is_absolute());
  CHECK(fs::exists(config.robot_file));
  REQUIRE(config.robot != nullptr);
  CHECK(config.robot->name() == "quadruped_8dof");
  CHECK(config.physics.plugin == "physics.ode");
  CHECK(config.physics.params.is_object());
  CHECK(config.neat.population_size == 10);
}

TEST_CASE("the resolved experiment reloads to the same experiment") {
  const ExperimentConfig config = morphodev::load_experiment(valid() / "growth.json", plugins());
  const json resolved = config.to_json();
  CHECK(resolved.at("development").at("params").contains("end"));
  CHECK(resolved.at("description") == "Growth over one generation.");
  const fs::path elsewhere = fs::path(MORPHODEV_BINARY_DIR) / "resolved" / "experiment.json";
  const ExperimentConfig again = morphodev::parse_experiment(resolved, elsewhere, plugins());
  CHECK(again.to_json() == resolved);
  // As written into a result folder, with the versions that made it.
  json recorded = resolved;
  recorded["morphodev_version"] = "0.1.0";
  recorded["physics"]["version"] = "1.0.0";
  CHECK(morphodev::parse_experiment(recorded, elsewhere, plugins()).to_json() == resolved);
}

TEST_CASE("a recorded robot is used and the robot file is not read") {
  const ExperimentConfig config = morphodev::load_experiment(valid() / "growth.json", plugins());
  json recorded = config.to_json();
  REQUIRE(recorded.at("robot_model") == config.robot->document());
  recorded["robot"] = (valid() / "no_such_robot.json").string();
  recorded["robot_model"]["name"] = "recorded_quadruped";
  const fs::path file = fs::path(MORPHODEV_BINARY_DIR) / "recorded" / "experiment.json";
  const ExperimentConfig again = morphodev::parse_experiment(recorded, file, plugins());
  CHECK(again.robot_embedded);
  CHECK(!config.robot_embedded);
  CHECK(again.robot->name() == "recorded_quadruped");
  CHECK(again.robot_file == valid() / "no_such_robot.json");
}

TEST_CASE("a recorded robot's problems are reported under /robot_model") {
  json recorded = morphodev::load_experiment(valid() / "growth.json", plugins()).to_json();
  recorded["robot_model"]["bodies"][0]["mass"] = -2.0;
  const fs::path file = fs::path(MORPHODEV_BINARY_DIR) / "recorded" / "experiment.json";
  try {
    morphodev::parse_experiment(recorded, file, plugins());
    FAIL("no error");
  } catch (const InputError& e) {
    REQUIRE(has_pointer(e.problems(), "/robot_model/bodies/0/mass"));
    CHECK(e.problems().front().file == file.string());
  }
}

TEST_CASE("an experiment that extends another is merged onto it") {
  const ExperimentConfig config = morphodev::load_experiment(valid() / "extended.json", plugins());
  CHECK(config.name == "valid_extended");
  CHECK(config.seed == 3);
  CHECK(config.development.plugin == "development.motion_range");
  CHECK(config.physics.plugin == "physics.ode");
  CHECK(fs::exists(config.robot_file));
}

TEST_CASE("a suite of variants names each experiment after its variant under the suite output") {
  const SuiteConfig suite = morphodev::load_suite(valid() / "suite_variants.json", plugins());
  CHECK(suite.name == "valid_variants");
  CHECK(suite.output == fs::path("results/v"));
  REQUIRE(suite.experiments.size() == 2);
  CHECK(suite.experiments[0].name == "nodev");
  CHECK(suite.experiments[1].name == "growth");
  CHECK(suite.experiments[0].development.plugin == "development.none");
  CHECK(suite.experiments[1].development.plugin == "development.growth");
  CHECK(suite.experiments[1].output == fs::path("results/v") / "growth");
}

TEST_CASE("a suite of files keeps the files' names and defaults its output to results/NAME") {
  const SuiteConfig suite = morphodev::load_suite(valid() / "suite_list.json", plugins());
  REQUIRE(suite.experiments.size() == 2);
  CHECK(suite.output == fs::path("results") / "valid_suite");
  CHECK(suite.experiments[0].name == "valid_experiment");
  CHECK(suite.experiments[1].output == fs::path("results") / "valid_suite" / "valid_growth");
}

TEST_CASE("a suite's base may be a file, its variants overriding fields") {
  const SuiteConfig suite = morphodev::load_suite(valid() / "suite_file_base.json", plugins());
  REQUIRE(suite.experiments.size() == 2);
  CHECK(suite.experiments[0].seed == 3);
  CHECK(suite.experiments[1].seed == 9);
  CHECK(suite.experiments[1].name == "two");
}

TEST_CASE("file kinds are told by $schema, else by keys") {
  CHECK(morphodev::detect_file_kind(json{{"$schema", "../schemas/suite.schema.json"}}) ==
        FileKind::kSuite);
  CHECK(morphodev::detect_file_kind(json{{"$schema", "x/robot.schema.json"}, {"robot", "r"}}) ==
        FileKind::kRobot);
  CHECK(morphodev::detect_file_kind(json{{"robot", "r.json"}}) == FileKind::kExperiment);
  CHECK(morphodev::detect_file_kind(json{{"bodies", json::array()}}) == FileKind::kRobot);
  CHECK(morphodev::detect_file_kind(json{{"variants", json::array()}}) == FileKind::kSuite);
  CHECK(morphodev::detect_file_kind(json{{"neurons", json::array()}}) == FileKind::kGenome);
  CHECK(morphodev::detect_file_kind(json{{"genome", json::object()}}) == FileKind::kGenome);
  CHECK(morphodev::detect_file_kind(json{{"$schema", "champion.schema.json"}}) ==
        FileKind::kGenome);
  // A checkpoint has "seed" and "generation" like an experiment: its format or its own keys win.
  CHECK(morphodev::detect_file_kind(json{{"format", "morphodev-checkpoint-1"}, {"seed", 1}}) ==
        FileKind::kCheckpoint);
  CHECK(morphodev::detect_file_kind(json{{"population", json::object()}, {"seed", 1}}) ==
        FileKind::kCheckpoint);
  CHECK(morphodev::detect_file_kind(json{{"$schema", "checkpoint.schema.json"}}) ==
        FileKind::kCheckpoint);
  CHECK(morphodev::detect_file_kind(json{{"colour", 1}}) == FileKind::kUnknown);
  CHECK(morphodev::detect_file_kind(json::array()) == FileKind::kUnknown);
}

TEST_CASE("loading an invalid experiment throws with every problem of the file") {
  json document = morphodev::read_json_file(valid() / "experiment.json");
  document["runs"] = 0;
  document["physics"] = {{"plugin", "physics.nothing"}};
  document["controller"] = {{"bias", "high"}};
  try {
    morphodev::parse_experiment(document, valid() / "edited.json", plugins());
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(has_pointer(e.problems(), "/runs"));
    CHECK(has_pointer(e.problems(), "/physics/plugin"));
    CHECK(has_pointer(e.problems(), "/controller/bias"));
  }
}

TEST_CASE("a missing experiment file is an input error") {
  CHECK_THROWS_AS(morphodev::load_experiment(valid() / "absent.json", plugins()), InputError);
  const auto problems = morphodev::validate_file(valid() / "absent.json", plugins());
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].message.find("cannot read") != std::string::npos);
}
