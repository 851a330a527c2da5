#pragma once

/// @file
/// Finds the parts of a JSON Schema that apply to a value or its children (internal).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace morphodev::detail {

/// The schemas, as written ("$ref" not followed), that the child `token` (object key or array
/// index) of `value` must match under `schema`: its "properties" entry and every matching
/// "patternProperties" entry, else "additionalProperties"; "items" or the "items" entry at the
/// index, else "additionalItems".
std::vector<const nlohmann::json*> child_schemas(const nlohmann::json& schema,
                                                 const nlohmann::json& value,
                                                 const std::string& token);

/// The subschemas that apply to a value described by `schema` (itself included).
std::vector<const nlohmann::json*> expand_schema(const nlohmann::json& root,
                                                 const nlohmann::json& schema);

/// fill_schema_defaults() with an explicit root for "$ref" resolution.
nlohmann::json fill_defaults(const nlohmann::json& document, const nlohmann::json& schema,
                             const nlohmann::json& root);

}  // namespace morphodev::detail
