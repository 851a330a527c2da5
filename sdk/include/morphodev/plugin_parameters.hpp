#pragma once

/// @file
/// Plugin parameters declared once. The schema states names, types, ranges and defaults; the
/// plugin lists its fields once, as `for_each_field(p, visit)` calling `visit("key", p.field)`
/// for each (the NeatParameters / Drake `Serialize` style), and reads them with read_fields().
/// The registry validates against the schema and fills its defaults before the factory runs,
/// so a plugin never checks a range the schema states.

#include <string>
#include <type_traits>

#include <nlohmann/json.hpp>

namespace morphodev {

/// `given` with every top-level default of `schema` it lacks (keys given stay as they are).
inline nlohmann::json with_schema_defaults(const nlohmann::json& schema, nlohmann::json given) {
  if (given.is_null()) given = nlohmann::json::object();
  const auto properties = schema.find("properties");
  if (properties == schema.end() || !properties->is_object() || !given.is_object()) return given;
  for (const auto& [key, property] : properties->items()) {
    if (!given.contains(key) && property.is_object() && property.contains("default")) {
      given[key] = property["default"];
    }
  }
  return given;
}

/// Reads every field that for_each_field(p, ...) names from parameters holding every key.
/// @throws nlohmann::json::exception when a key is missing or has another type.
template <typename P>
void read_fields(const nlohmann::json& complete, P& p) {
  for_each_field(p, [&complete](const char* key, auto& field) {
    field = complete.at(key).template get<std::decay_t<decltype(field)>>();
  });
}

}  // namespace morphodev
