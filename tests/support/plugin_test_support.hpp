#pragma once

/// @file
/// What the plugin tests share: the build's plugins, resolving and creating one by name, and
/// reading problems out of an InputError.

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "morphodev/development.hpp"
#include "morphodev/plugin_parameters.hpp"
#include "morphodev/plugin_registry.hpp"

namespace morphodev::testing {

/// The plugins of this build (its plugins/ folder only, whatever MORPHODEV_PLUGIN_PATH says).
inline const PluginRegistry& build_plugins() {
  static const PluginRegistry registry =
      PluginRegistry::discover({MORPHODEV_BINARY_DIR "/plugins"});
  return registry;
}

/// A plugin's parameters resolved as an experiment file "test.json" would have them.
inline nlohmann::json resolve(PluginKind kind, const std::string& name,
                              const nlohmann::json& params) {
  return build_plugins().resolve_parameters(kind, name, params, "test.json",
                                            std::string("/") + to_string(kind));
}

/// A plugin object made from resolved parameters.
template <typename Interface>
std::shared_ptr<Interface> make(const std::string& name, const nlohmann::json& params) {
  return build_plugins().create<Interface>(name,
                                           resolve(PluginKindOf<Interface>::value, name, params));
}

/// Where a plugin's field list and its schema disagree, empty when they agree: read from the
/// parameters the registry completes from {} (the schema's defaults), each field listed by
/// for_each_field(p, visit) must hold its key's schema default, and every schema property
/// must have a field.
template <typename P>
std::string field_list_mismatches(const std::string& name) {
  const PluginInfo* info = build_plugins().find(name);
  if (info == nullptr) return "no plugin " + name;
  const nlohmann::json resolved = resolve(info->kind, name, nlohmann::json::object());
  P p;
  read_fields(resolved, p);
  std::string mismatches;
  std::size_t listed = 0;
  for_each_field(p, [&](const char* key, auto& field) {
    ++listed;
    const auto property = info->parameters_schema.at("properties").find(key);
    if (property == info->parameters_schema.at("properties").end()) {
      mismatches += std::string(" field ") + key + " is not in the schema;";
    } else if (!property->contains("default") || nlohmann::json(field) != property->at("default")) {
      mismatches += std::string(" field ") + key + " = " + nlohmann::json(field).dump() +
                    " is not the schema's default;";
    }
  });
  if (listed != info->parameters_schema.at("properties").size()) {
    mismatches += " the schema has " +
                  std::to_string(info->parameters_schema.at("properties").size()) +
                  " properties, the field list " + std::to_string(listed) + ";";
  }
  return mismatches;
}

/// A development strategy's morphology at a generation of a 300-generation run.
inline MorphologyParameters at(const DevelopmentStrategy& strategy, int generation) {
  DevelopmentClock clock;
  clock.generation = generation;
  clock.total_generations = 300;
  return strategy.at(clock);
}

/// Whether one of the error's problems lies at (or under) the pointer and mentions the word.
inline bool mentions(const InputError& error, const std::string& pointer, const std::string& word) {
  for (const Problem& problem : error.problems()) {
    if (problem.pointer.rfind(pointer, 0) == 0 &&
        problem.to_string().find(word) != std::string::npos) {
      return true;
    }
  }
  return false;
}

}  // namespace morphodev::testing
