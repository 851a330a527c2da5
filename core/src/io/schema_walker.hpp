#pragma once

/// @file
/// Finds the parts of a JSON Schema that apply at a place in a document (internal).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace morphodev::detail {

/// The subschemas (objects) that apply to the value at `tokens` of `document`: local "$ref"s
/// followed, allOf/anyOf/oneOf/then/else branches included. Empty when the place is unknown.
std::vector<const nlohmann::json*> subschemas_at(const nlohmann::json& root,
                                                 const nlohmann::json& document,
                                                 const std::vector<std::string>& tokens);

/// The subschemas that apply to a value described by `schema` (itself included).
std::vector<const nlohmann::json*> expand_schema(const nlohmann::json& root,
                                                 const nlohmann::json& schema);

/// fill_schema_defaults() with an explicit root for "$ref" resolution.
nlohmann::json fill_defaults(const nlohmann::json& document, const nlohmann::json& schema,
                             const nlohmann::json& root);

}  // namespace morphodev::detail
