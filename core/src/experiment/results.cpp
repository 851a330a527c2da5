#include "morphodev/experiment/results.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "morphodev/experiment/result_files.hpp"
#include "morphodev/io/json_file.hpp"

namespace morphodev {

namespace fs = std::filesystem;

Champion read_champion(const fs::path& file) {
  return champion_from_json(read_json_file(file), file);
}

Champion champion_from_json(const nlohmann::json& document, const fs::path& file) {
  Champion champion;
  champion.file = file;
  const std::string name = file.string();
  std::vector<Problem> problems = result_files::champion_schema_problems(document, name);
  if (!problems.empty()) throw InputError(std::move(problems));
  if (document.is_object() && document.contains("genome")) {
    champion.genome = neat::Genome::from_json(document.at("genome"), name, "/genome");
    if (document.contains("fitness")) {
      if (!document["fitness"].is_number()) throw InputError(name, "/fitness", "expected a number");
      champion.fitness = document["fitness"].get<double>();
    }
    for (auto [key, value] : {std::pair{"generation", &champion.generation},
                              std::pair{"run", &champion.run}}) {
      if (!document.contains(key)) continue;
      const nlohmann::json& field = document[key];
      if (!field.is_number_integer() || field.get<long long>() < -1 ||
          field.get<long long>() > std::numeric_limits<int>::max()) {
        throw InputError(name, std::string("/") + key, "expected an integer of at least -1");
      }
      *value = field.get<int>();
    }
  } else {
    champion.genome = neat::Genome::from_json(document, name);
  }
  return champion;
}

bool is_experiment_results(const fs::path& folder) {
  return fs::is_regular_file(folder / result_files::kExperimentFile) &&
         (fs::exists(folder / result_files::kSummaryFile) || !run_folders(folder).empty());
}

std::vector<fs::path> experiment_results_in(const fs::path& suite) {
  std::vector<fs::path> folders;
  if (!fs::is_directory(suite)) return folders;
  for (const fs::directory_entry& entry : fs::directory_iterator(suite)) {
    if (entry.is_directory() && is_experiment_results(entry.path())) {
      folders.push_back(entry.path());
    }
  }
  std::sort(folders.begin(), folders.end());
  return folders;
}

std::vector<fs::path> run_folders(const fs::path& experiment) {
  std::vector<fs::path> folders;
  if (!fs::is_directory(experiment)) return folders;
  for (const fs::directory_entry& entry : fs::directory_iterator(experiment)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_directory() && result_files::run_number(name)) folders.push_back(entry.path());
  }
  std::sort(folders.begin(), folders.end());
  return folders;
}

ExperimentConfig load_results_experiment(const fs::path& experiment,
                                         const PluginRegistry& plugins) {
  const fs::path file = experiment / result_files::kExperimentFile;
  nlohmann::json document = read_json_file(file);
  std::vector<Problem> problems;
  for (const char* key : {"physics", "development", "fitness"}) {
    if (!document.contains(key) || !document[key].is_object()) continue;
    nlohmann::json& choice = document[key];
    if (!choice.contains("version")) continue;
    const std::string recorded = choice["version"].get<std::string>();
    const PluginInfo* info = plugins.find(choice.value("plugin", ""));
    if (info != nullptr && info->version != recorded) {
      problems.push_back({file.string(), std::string("/") + key + "/version",
                          "these results were made with " + info->name + " " + recorded +
                              ", the loaded plugin is " + info->version});
    }
    choice.erase("version");
  }
  if (!problems.empty()) throw InputError(problems);
  document.erase("morphodev_version");
  return parse_experiment(document, file, plugins);
}

std::string robot_notice(const ExperimentConfig& config) {
  const std::string robot = config.robot_file.string();
  const std::string source = config.source_file.string();
  if (!config.robot_embedded) {
    return "note: " + source + " records no copy of its robot (results made before morphodev " +
           "recorded one); using the robot file " + robot + " as it is now";
  }
  nlohmann::json on_disk;
  try {
    on_disk = read_json_file(config.robot_file);
  } catch (const InputError&) {
    return "note: the robot file " + robot + " cannot be read; using the robot recorded in " +
           source;
  }
  if (on_disk != config.robot->document()) {
    return "note: the robot file " + robot + " has changed since " + source +
           " was written; using the robot recorded there";
  }
  return "";
}

}  // namespace morphodev
