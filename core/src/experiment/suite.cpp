#include <map>

#include "experiment/config_internal.hpp"
#include "morphodev/experiment/config.hpp"
#include "morphodev/io/json_file.hpp"
#include "morphodev/io/json_schema.hpp"

namespace morphodev {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// The experiments listed by file.
void load_listed(const json& document, const fs::path& file, const PluginRegistry& plugins,
                 SuiteConfig* suite, std::vector<Problem>* problems) {
  const json& list = document.at("experiments");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const fs::path path = file.parent_path() / list[i].get<std::string>();
    const std::string pointer = append_pointer("/experiments", i);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) {
      problems->push_back({file.string(), pointer, "no such experiment file: " + path.string()});
      continue;
    }
    try {
      const json experiment = read_json_file(path);
      suite->experiments.push_back(
          detail::parse_experiment_into(experiment, path, plugins, problems));
    } catch (const InputError& e) {
      problems->insert(problems->end(), e.problems().begin(), e.problems().end());
    }
  }
}

/// The base experiment plus each variant's merge patch.
void load_variants(const json& document, const fs::path& file, const PluginRegistry& plugins,
                   SuiteConfig* suite, std::vector<Problem>* problems) {
  json base;
  fs::path anchor = file;  // relative paths of the base are relative to this file
  std::string base_file = file.string();
  std::string base_prefix = "/base";
  if (document.at("base").is_string()) {
    anchor = file.parent_path() / document.at("base").get<std::string>();
    base_file = anchor.string();
    base_prefix = "";
    try {
      base = read_json_file(anchor);
    } catch (const InputError& e) {
      problems->push_back({file.string(), "/base", "cannot read the base experiment " + base_file});
      problems->insert(problems->end(), e.problems().begin(), e.problems().end());
      return;
    }
    if (!base.is_object()) {
      problems->push_back({base_file, "", "expected an experiment (a JSON object)"});
      return;
    }
  } else {
    base = document.at("base");
  }
  const json& variants = document.at("variants");
  for (std::size_t i = 0; i < variants.size(); ++i) {
    const json& variant = variants[i];
    const json patch = variant.value("override", json::object());
    json merged = base;
    merged.merge_patch(patch);
    if (!patch.contains("name")) merged["name"] = variant.at("name");
    if (!patch.contains("description") && variant.contains("description")) {
      merged["description"] = variant.at("description");
    }
    std::vector<Problem> found;
    ExperimentConfig experiment = detail::parse_experiment_into(merged, anchor, plugins, &found);
    detail::attribute_problems(&found, anchor.string(), patch, file.string(),
                               append_pointer("/variants", i) + "/override", base_file,
                               base_prefix);
    problems->insert(problems->end(), found.begin(), found.end());
    suite->experiments.push_back(std::move(experiment));
  }
}

SuiteConfig parse_suite(const json& document, const fs::path& file, const PluginRegistry& plugins,
                        std::vector<Problem>* problems) {
  SuiteConfig suite;
  suite.source_file = file;
  const std::string name = file.string();
  std::vector<Problem> schema = validate_json(document, builtin_schema("suite.schema.json"), name);
  if (!schema.empty()) {
    problems->insert(problems->end(), schema.begin(), schema.end());
    return suite;
  }
  suite.name = document.at("name").get<std::string>();
  suite.output = document.contains("output") ? fs::path(document.at("output").get<std::string>())
                                             : fs::path("results") / suite.name;
  const bool listed = document.contains("experiments");
  const bool based = document.contains("base") || document.contains("variants");
  if (listed == based) {
    problems->push_back({name, "",
                         listed
                             ? "give either \"experiments\" or \"base\" and \"variants\", not both"
                             : "missing required key \"experiments\" (or \"base\" and "
                               "\"variants\")"});
    return suite;
  }
  if (based && !document.contains("base")) {
    problems->push_back(
        {name, "", "missing required key \"base\" (the variants' base experiment)"});
    return suite;
  }
  if (based && !document.contains("variants")) {
    problems->push_back({name, "", "missing required key \"variants\""});
    return suite;
  }
  if (listed) {
    load_listed(document, file, plugins, &suite, problems);
  } else {
    load_variants(document, file, plugins, &suite, problems);
  }
  std::map<std::string, std::size_t> names;
  for (std::size_t i = 0; i < suite.experiments.size(); ++i) {
    ExperimentConfig& experiment = suite.experiments[i];
    const auto [it, fresh] = names.emplace(experiment.name, i);
    if (!fresh) {
      problems->push_back({name, append_pointer(listed ? "/experiments" : "/variants", i),
                           "two experiments are named \"" + experiment.name +
                               "\"; their output folders would collide"});
    }
    experiment.output = suite.output / experiment.name;
  }
  return suite;
}

}  // namespace

SuiteConfig load_suite(const fs::path& file, const PluginRegistry& plugins) {
  const json document = read_json_file(file);
  std::vector<Problem> problems;
  SuiteConfig suite = parse_suite(document, file, plugins, &problems);
  if (!problems.empty()) throw InputError(detail::unique_problems(problems));
  return suite;
}

namespace detail {

/// Every problem of a suite document (used by validate_file).
std::vector<Problem> check_suite(const json& document, const fs::path& file,
                                 const PluginRegistry& plugins) {
  std::vector<Problem> problems;
  parse_suite(document, file, plugins, &problems);
  return problems;
}

}  // namespace detail
}  // namespace morphodev
