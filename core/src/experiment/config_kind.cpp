#include <string>

#include "experiment/config_internal.hpp"
#include "morphodev/experiment/config.hpp"
#include "morphodev/experiment/result_files.hpp"
#include "morphodev/io/json_file.hpp"
#include "morphodev/neat/genome.hpp"

namespace morphodev {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

bool has_any(const json& document, std::initializer_list<const char*> keys) {
  for (const char* key : keys) {
    if (document.contains(key)) return true;
  }
  return false;
}

std::vector<Problem> check_genome(const json& document, const std::string& file) {
  // A champion file wraps the genome with its fitness and generation.
  const bool champion = document.contains("genome") && document.at("genome").is_object();
  const json& genome = champion ? document.at("genome") : document;
  const std::string base = champion ? "/genome" : "";
  std::vector<Problem> problems = result_files::champion_schema_problems(document, file);
  if (!problems.empty()) return problems;
  try {
    neat::Genome::from_json(genome, file, base);
  } catch (const InputError& e) {
    return e.problems();
  }
  return {};
}

}  // namespace

FileKind detect_file_kind(const json& document) {
  if (!document.is_object()) return FileKind::kUnknown;
  const auto schema = document.find("$schema");
  if (schema != document.end() && schema->is_string()) {
    const std::string name = fs::path(schema->get<std::string>()).filename().string();
    if (name == "experiment.schema.json") return FileKind::kExperiment;
    if (name == "suite.schema.json") return FileKind::kSuite;
    if (name == "robot.schema.json") return FileKind::kRobot;
    if (name == "genome.schema.json" || name == "champion.schema.json") return FileKind::kGenome;
    if (name == "checkpoint.schema.json") return FileKind::kCheckpoint;
  }
  const auto format = document.find("format");
  if ((format != document.end() && *format == result_files::kCheckpointFormat) ||
      has_any(document, {"population", "wall_seconds", "best_ever"})) {
    return FileKind::kCheckpoint;
  }
  if (has_any(document, {"bodies", "joints", "controlled_joints", "tracked_point"})) {
    return FileKind::kRobot;
  }
  if (has_any(document, {"experiments", "variants", "base"})) return FileKind::kSuite;
  if (has_any(document, {"neurons", "links", "genome"})) return FileKind::kGenome;
  if (has_any(document, {"robot", "extends", "physics", "development", "fitness", "controller",
                         "evaluation", "neat", "runs", "generations", "seed"})) {
    return FileKind::kExperiment;
  }
  return FileKind::kUnknown;
}

std::vector<Problem> validate_file(const fs::path& file, const PluginRegistry& plugins) {
  const std::string name = file.string();
  try {
    const json document = read_json_file(file);
    switch (detect_file_kind(document)) {
      case FileKind::kRobot:
        return RobotModel::check(document, name);
      case FileKind::kSuite:
        return detail::unique_problems(detail::check_suite(document, file, plugins));
      case FileKind::kGenome:
        return check_genome(document, name);
      case FileKind::kCheckpoint:
        return result_files::checkpoint_schema_problems(document, name);
      case FileKind::kExperiment: {
        std::vector<Problem> problems;
        detail::parse_experiment_into(document, file, plugins, &problems);
        return detail::unique_problems(problems);
      }
      case FileKind::kUnknown:
        break;
    }
    if (!document.is_object()) {
      return {
          {name, "", "expected a JSON object (an experiment, suite, robot, genome or checkpoint)"}};
    }
    return {{name, "",
             "cannot tell what this file is: expected an experiment (\"robot\", ...), a suite "
             "(\"experiments\" or \"base\" + \"variants\"), a robot (\"bodies\", \"joints\"), "
             "a genome (\"neurons\", \"links\"), a champion (\"genome\") or a checkpoint "
             "(\"population\"); a \"$schema\" key names the kind"}};
  } catch (const InputError& e) {
    return e.problems();
  } catch (const std::exception& e) {
    return {{name, "", std::string("cannot validate: ") + e.what()}};
  }
}

}  // namespace morphodev
