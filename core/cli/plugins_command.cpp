/// @file
/// `morphodev plugins [--json]`: every plugin found on the search path (kind, name, version,
/// library, description, parameter table), the libraries refused and why, and the search path.

#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "morphodev/plugin_registry.hpp"

namespace morphodev::cli {

namespace {

/// One row of a plugin's parameter table, read from its schema's top-level "properties".
struct ParameterRow {
  std::string name;
  std::string type;
  nlohmann::json default_value;  // null when the schema gives none
  std::string description;
  nlohmann::json schema;
};

/// "number", "string|null", "array of number"; "" when the schema says nothing.
std::string type_text(const nlohmann::json& property) {
  std::string text;
  const auto type = property.find("type");
  if (type != property.end() && type->is_string()) {
    text = type->get<std::string>();
  } else if (type != property.end() && type->is_array()) {
    for (const auto& t : *type) text += (text.empty() ? "" : "|") + t.get<std::string>();
  } else if (property.contains("enum")) {
    text = "enum";
  }
  const auto items = property.find("items");
  if (text == "array" && items != property.end() && items->is_object()) {
    const std::string item_type = type_text(*items);
    if (!item_type.empty()) text += " of " + item_type;
  }
  return text;
}

/// The schema's constraints in a few words: "one of: a, b", ">= 0", "3 items".
std::string constraints_text(const nlohmann::json& property) {
  std::vector<std::string> parts;
  if (const auto e = property.find("enum"); e != property.end() && e->is_array()) {
    std::string values;
    for (const auto& v : *e) values += (values.empty() ? "" : ", ") + v.dump();
    parts.push_back("one of: " + values);
  }
  for (const auto& [key, op] :
       std::vector<std::pair<std::string, std::string>>{{"minimum", ">= "},
                                                        {"exclusiveMinimum", "> "},
                                                        {"maximum", "<= "},
                                                        {"exclusiveMaximum", "< "}}) {
    if (const auto v = property.find(key); v != property.end() && v->is_number()) {
      parts.push_back(op + v->dump());
    }
  }
  const auto min_items = property.find("minItems");
  const auto max_items = property.find("maxItems");
  if (min_items != property.end() && max_items != property.end() && *min_items == *max_items) {
    parts.push_back(min_items->dump() + " items");
  }
  std::string text;
  for (const std::string& part : parts) text += (text.empty() ? "" : "; ") + part;
  return text;
}

std::vector<ParameterRow> parameter_rows(const nlohmann::json& schema) {
  std::vector<ParameterRow> rows;
  const auto properties = schema.find("properties");
  if (properties == schema.end() || !properties->is_object()) return rows;
  for (const auto& [name, property] : properties->items()) {
    ParameterRow row;
    row.name = name;
    row.schema = property;
    if (property.is_object()) {
      row.type = type_text(property);
      row.default_value = property.value("default", nlohmann::json());
      row.description = property.value("description", std::string());
      const std::string constraints = constraints_text(property);
      if (!constraints.empty()) {
        row.description += (row.description.empty() ? "(" : " (") + constraints + ")";
      }
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

nlohmann::json to_json(const PluginRegistry& registry) {
  nlohmann::json document;
  document["search_path"] = nlohmann::json::array();
  for (const auto& folder : registry.search_path()) document["search_path"].push_back(folder);
  document["plugins"] = nlohmann::json::array();
  for (const PluginInfo& info : registry.plugins()) {
    nlohmann::json parameters = nlohmann::json::array();
    for (const ParameterRow& row : parameter_rows(info.parameters_schema)) {
      parameters.push_back({{"name", row.name},
                            {"type", row.type},
                            {"default", row.default_value},
                            {"description", row.description}});
    }
    document["plugins"].push_back({{"name", info.name},
                                   {"kind", to_string(info.kind)},
                                   {"version", info.version},
                                   {"library", info.library.string()},
                                   {"description", info.description},
                                   {"parameters", std::move(parameters)},
                                   {"parameters_schema", info.parameters_schema}});
  }
  document["refused"] = nlohmann::json::array();
  for (const PluginRefusal& refusal : registry.refusals()) {
    document["refused"].push_back(
        {{"library", refusal.library.string()}, {"reason", refusal.reason}});
  }
  return document;
}

void print_table(const std::vector<ParameterRow>& rows) {
  std::vector<std::vector<std::string>> cells{{"name", "type", "default", "description"}};
  for (const ParameterRow& row : rows) {
    cells.push_back({row.name, row.type,
                     row.default_value.is_null() ? "-" : row.default_value.dump(),
                     row.description});
  }
  std::vector<std::size_t> width(3, 0);
  for (const auto& line : cells) {
    for (std::size_t c = 0; c < width.size(); ++c) width[c] = std::max(width[c], line[c].size());
  }
  for (const auto& line : cells) {
    std::string text = "    ";
    for (std::size_t c = 0; c < width.size(); ++c) {
      text += line[c] + std::string(width[c] - line[c].size() + 2, ' ');
    }
    std::cout << text << line[3] << '\n';
  }
}

void print_text(const PluginRegistry& registry) {
  std::cout << "Plugin search path:\n";
  if (registry.search_path().empty()) std::cout << "  (no folder found)\n";
  for (const auto& folder : registry.search_path()) std::cout << "  " << folder.string() << '\n';
  std::cout << '\n' << registry.plugins().size() << " plugin(s) found\n";
  for (const PluginInfo& info : registry.plugins()) {
    std::cout << '\n' << info.name << ' ' << info.version << "  [" << to_string(info.kind) << "]\n";
    if (!info.description.empty()) std::cout << "  " << info.description << '\n';
    std::cout << "  library: " << info.library.string() << '\n';
    const std::vector<ParameterRow> rows = parameter_rows(info.parameters_schema);
    if (rows.empty()) {
      std::cout << "  parameters: none\n";
    } else {
      std::cout << "  parameters:\n";
      print_table(rows);
    }
  }
  for (const PluginRefusal& refusal : registry.refusals()) {
    std::cerr << "morphodev plugins: refused " << refusal.reason << '\n';
  }
}

int list_plugins(bool as_json) {
  const PluginRegistry& registry = PluginRegistry::instance();
  if (as_json) {
    std::cout << to_json(registry).dump(2) << '\n';
  } else {
    print_text(registry);
  }
  return 0;
}

}  // namespace

void add_plugins_command(CLI::App& app, Action& action) {
  auto as_json = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand(
      "plugins",
      "List every plugin found on the search path (MORPHODEV_PLUGIN_PATH, the build's and the "
      "install's plugin folders): kind, name, version, library, parameters; and refused "
      "libraries with the reason");
  command->add_flag("--json", *as_json,
                    "One JSON object: search_path, plugins (with parameter tables and schemas), "
                    "refused");
  command->callback([as_json, &action] { action = [as_json] { return list_plugins(*as_json); }; });
}

}  // namespace morphodev::cli
