#include "morphodev/experiment/config.hpp"

#include <cmath>
#include <set>

#include "experiment/config_internal.hpp"
#include "morphodev/development.hpp"
#include "morphodev/io/json_file.hpp"
#include "morphodev/io/json_schema.hpp"
#include "morphodev/io/number_text.hpp"

namespace morphodev {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kMaxExtendsDepth = 16;

/// The document with its "extends" chain applied (RFC 7386), paths of bases made absolute.
json expand_extends(const json& document, const fs::path& file, int depth,
                    std::vector<Problem>* problems) {
  if (!document.is_object() || !document.contains("extends")) return document;
  const json& extends = document.at("extends");
  json own = document;
  own.erase("extends");
  if (!extends.is_string()) return own;  // the schema reports the type
  const fs::path base_file = file.parent_path() / extends.get<std::string>();
  if (depth >= kMaxExtendsDepth) {
    problems->push_back({file.string(), "/extends",
                         "\"extends\" chain deeper than " + std::to_string(kMaxExtendsDepth) +
                             " files (a cycle?)"});
    return own;
  }
  json base;
  try {
    base = read_json_file(base_file);
  } catch (const InputError& e) {
    problems->push_back(
        {file.string(), "/extends", "cannot use the base experiment " + base_file.string()});
    for (const Problem& p : e.problems()) problems->push_back(p);
    return own;
  }
  if (!base.is_object()) {
    problems->push_back({base_file.string(), "", "expected an experiment object"});
    return own;
  }
  base = expand_extends(base, base_file, depth + 1, problems);
  if (base.contains("robot") && base["robot"].is_string()) {
    const fs::path robot = base["robot"].get<std::string>();
    if (robot.is_relative()) {
      base["robot"] = fs::absolute(base_file.parent_path() / robot).lexically_normal().string();
    }
  }
  base.erase("name");  // a derived experiment never inherits its base's name
  if (own.contains("robot")) base.erase("robot_model");  // a new robot file, not the base's copy
  base.merge_patch(own);
  return base;
}

/// Whether `value` is a positive integer multiple of `unit` (to rounding).
bool is_multiple(double value, double unit) {
  const double ratio = value / unit;
  const double rounded = std::round(ratio);
  return rounded >= 1.0 && std::abs(ratio - rounded) <= 1e-9 * std::max(1.0, ratio);
}

/// Top-level keys with a schema problem: their semantic checks are skipped.
std::set<std::string> broken_keys(const std::vector<Problem>& problems, const std::string& file) {
  std::set<std::string> keys;
  for (const Problem& p : problems) {
    if (p.file != file) continue;
    const std::size_t end = p.pointer.find('/', 1);
    keys.insert(p.pointer.empty() ? ""
                                  : p.pointer.substr(1, end == std::string::npos ? end : end - 1));
  }
  return keys;
}

/// The robot embedded as "robot_model"; its problems are reported at /robot_model/....
void load_embedded_robot(const json& document, const fs::path& file, ExperimentConfig* config,
                         std::vector<Problem>* problems) {
  try {
    config->robot =
        std::make_shared<const RobotModel>(RobotModel::from_json(document.at("robot_model"), ""));
    config->robot_embedded = true;
  } catch (const InputError& e) {
    for (const Problem& p : e.problems()) {
      problems->push_back({file.string(), "/robot_model" + p.pointer, p.message});
    }
  }
}

void load_robot(const json& document, const fs::path& file, ExperimentConfig* config,
                std::vector<Problem>* problems) {
  const fs::path given = document.at("robot").get<std::string>();
  const fs::path path =
      fs::absolute(given.is_absolute() ? given : file.parent_path() / given).lexically_normal();
  if (document.contains("robot_model") && document.at("robot_model").is_object()) {
    config->robot_file = path;  // kept for reference; not read
    load_embedded_robot(document, file, config, problems);
    return;
  }
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    problems->push_back({file.string(), "/robot", "no such robot file: " + path.string()});
    return;
  }
  config->robot_file = path;
  try {
    config->robot = std::make_shared<const RobotModel>(RobotModel::load(path));
  } catch (const InputError& e) {
    problems->push_back(
        {file.string(), "/robot",
         "the robot file " + path.string() + " is not valid (its problems follow)"});
    for (const Problem& p : e.problems()) problems->push_back(p);
  }
}

PluginChoice resolve_choice(const json& document, const char* key, PluginKind kind,
                            const std::string& file, const PluginRegistry& plugins,
                            std::vector<Problem>* problems) {
  PluginChoice choice;
  choice.plugin = document.at(key).at("plugin").get<std::string>();
  const json params = document.at(key).value("params", json::object());
  try {
    choice.params =
        plugins.resolve_parameters(kind, choice.plugin, params, file, std::string("/") + key);
  } catch (const InputError& e) {
    for (const Problem& p : e.problems()) problems->push_back(p);
  }
  return choice;
}

void read_controller(const json& c, ControllerConfig* controller) {
  controller->input_amplitude = c.at("input_amplitude").get<double>();
  controller->input_phase_step = c.at("input_phase_step").get<double>();
  controller->bias = c.at("bias").get<double>();
  controller->control_period = c.at("control_period").get<double>();
  controller->activations_per_step = c.at("activations_per_step").get<int>();
  controller->flush_per_step = c.at("flush_per_step").get<bool>();
  controller->output_mapping = c.at("output_mapping").get<std::string>();
}

void read_evaluation(const json& e, EvaluationConfig* evaluation) {
  evaluation->duration = e.at("duration").get<double>();
  evaluation->physics_step = e.at("physics_step").get<double>();
  evaluation->fitness_floor = e.at("fitness_floor").get<double>();
  evaluation->warmup = e.at("warmup").get<double>();
}

/// Runs the development strategy over the run and resolves the robot with what it sets.
void check_development(const ExperimentConfig& config, const std::string& file,
                       const PluginRegistry& plugins, std::vector<Problem>* problems) {
  try {
    const std::shared_ptr<DevelopmentStrategy> strategy =
        plugins.create<DevelopmentStrategy>(config.development.plugin, config.development.params);
    for (const int generation : {0, config.generations / 2, config.generations}) {
      DevelopmentClock clock;
      clock.generation = generation;
      clock.total_generations = config.generations;
      try {
        config.robot->resolve(strategy->at(clock));
      } catch (const InputError& e) {
        for (const Problem& p : e.problems()) {
          problems->push_back({file, "/development",
                               "at generation " + std::to_string(generation) + " " +
                                   config.development.plugin + " does not fit robot \"" +
                                   config.robot->name() + "\": " + p.message});
        }
        return;
      }
    }
  } catch (const std::exception& e) {
    problems->push_back({file, "/development/params", e.what()});
  }
}

}  // namespace

namespace detail {

ExperimentConfig parse_experiment_into(const json& document, const fs::path& file,
                                       const PluginRegistry& plugins,
                                       std::vector<Problem>* problems) {
  const std::string name = file.string();
  ExperimentConfig config;
  config.source_file = file;
  if (!document.is_object()) {
    problems->push_back({name, "", "expected an experiment (a JSON object)"});
    return config;
  }
  std::vector<Problem> found;
  const json merged = expand_extends(document, file, 0, &found);
  if (!found.empty()) {  // without its base the experiment cannot be checked further
    problems->insert(problems->end(), found.begin(), found.end());
    return config;
  }
  const json& schema = builtin_schema("experiment.schema.json");
  std::vector<Problem> schema_problems = validate_json(merged, schema, name);
  const std::set<std::string> broken = broken_keys(schema_problems, name);
  found.insert(found.end(), schema_problems.begin(), schema_problems.end());
  const json filled = fill_schema_defaults(merged, schema);
  auto ok = [&](const char* key) { return broken.count(key) == 0 && filled.contains(key); };

  config.name = ok("name") ? filled.at("name").get<std::string>() : file.stem().string();
  if (ok("description")) config.description = filled.at("description").get<std::string>();
  if (ok("seed")) config.seed = filled.at("seed").get<std::uint64_t>();
  if (ok("runs")) config.runs = filled.at("runs").get<int>();
  if (ok("generations")) config.generations = filled.at("generations").get<int>();
  if (ok("robot")) load_robot(filled, file, &config, &found);
  const std::pair<const char*, PluginKind> kinds[] = {{"physics", PluginKind::kPhysics},
                                                      {"development", PluginKind::kDevelopment},
                                                      {"fitness", PluginKind::kFitness}};
  for (const auto& [key, kind] : kinds) {
    if (!ok(key)) continue;
    PluginChoice choice = resolve_choice(filled, key, kind, name, plugins, &found);
    (std::string(key) == "physics"       ? config.physics
     : std::string(key) == "development" ? config.development
                                         : config.fitness) = std::move(choice);
  }
  if (ok("controller")) read_controller(filled.at("controller"), &config.controller);
  if (ok("evaluation")) read_evaluation(filled.at("evaluation"), &config.evaluation);
  if (ok("controller") && ok("evaluation")) {
    const double step = config.evaluation.physics_step;
    const double period = config.controller.control_period;
    if (!is_multiple(period, step)) {
      found.push_back({name, "/controller/control_period",
                       "must be a positive multiple of evaluation.physics_step (" +
                           number_text(step) + "), got " + number_text(period)});
    } else if (!is_multiple(config.evaluation.duration, period)) {
      found.push_back({name, "/evaluation/duration",
                       "must be a positive multiple of controller.control_period (" +
                           number_text(period) + "), got " +
                           number_text(config.evaluation.duration)});
    }
    if (config.evaluation.warmup != 0.0 && !is_multiple(config.evaluation.warmup, step)) {
      found.push_back({name, "/evaluation/warmup",
                       "must be 0 or a positive multiple of evaluation.physics_step (" +
                           number_text(step) + "), got " + number_text(config.evaluation.warmup)});
    }
  }
  if (ok("neat")) {
    try {
      config.neat = neat::NeatParameters::from_json(filled.at("neat"), name, "/neat");
    } catch (const InputError& e) {
      found.insert(found.end(), e.problems().begin(), e.problems().end());
    }
  }
  config.output = ok("output") ? fs::path(filled.at("output").get<std::string>())
                               : fs::path("results") / config.name;
  if (found.empty() && config.robot) check_development(config, name, plugins, &found);
  if (document.contains("extends") && document.at("extends").is_string()) {
    const std::string base =
        (file.parent_path() / document.at("extends").get<std::string>()).string();
    attribute_problems(&found, name, document, name, "", base, "");
  }
  problems->insert(problems->end(), found.begin(), found.end());
  return config;
}

}  // namespace detail

json ExperimentConfig::to_json() const {
  json j;
  j["name"] = name;
  if (!description.empty()) j["description"] = description;
  j["seed"] = seed;
  j["runs"] = runs;
  j["generations"] = generations;
  j["robot"] = robot_file.string();
  if (robot) j["robot_model"] = robot->document();
  for (const auto& [key, choice] :
       {std::pair<const char*, const PluginChoice*>{"physics", &physics},
        {"development", &development},
        {"fitness", &fitness}}) {
    j[key] = {{"plugin", choice->plugin},
              {"params", choice->params.is_null() ? json::object() : choice->params}};
  }
  j["controller"] = {{"input_amplitude", controller.input_amplitude},
                     {"input_phase_step", controller.input_phase_step},
                     {"bias", controller.bias},
                     {"control_period", controller.control_period},
                     {"activations_per_step", controller.activations_per_step},
                     {"flush_per_step", controller.flush_per_step},
                     {"output_mapping", controller.output_mapping}};
  j["evaluation"] = {{"duration", evaluation.duration},
                     {"physics_step", evaluation.physics_step},
                     {"fitness_floor", evaluation.fitness_floor},
                     {"warmup", evaluation.warmup}};
  j["neat"] = neat.to_json();
  j["output"] = output.string();
  return j;
}

ExperimentConfig parse_experiment(const json& document, const fs::path& file,
                                  const PluginRegistry& plugins) {
  std::vector<Problem> problems;
  ExperimentConfig config = detail::parse_experiment_into(document, file, plugins, &problems);
  if (!problems.empty()) throw InputError(detail::unique_problems(problems));
  return config;
}

ExperimentConfig load_experiment(const fs::path& file, const PluginRegistry& plugins) {
  return parse_experiment(read_json_file(file), file, plugins);
}

}  // namespace morphodev
