#pragma once

/// @file
/// JSON Schema validation (valijson) with plain-word problems, and the schemas built into the
/// core.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphodev/errors.hpp"

namespace morphodev {

/// Validates with valijson (draft 7 as far as valijson goes); one Problem per violation,
/// pointer = base_pointer + the violation's JSON pointer, message = what was expected, in plain
/// words (e.g. "expected a number, got a string", "unknown key \"foo\"", "missing required key
/// \"robot\"", "must be >= 0"). valijson says where the document fails; the message is worked
/// out from the schema and the value there, keyword by keyword, never from valijson's wording
/// (keywords not covered, e.g. "contains", are named: "does not satisfy the schema's
/// \"contains\""). Thread-safe; parsed schemas are cached.
/// @throws InputError (file "<schema>") when the schema itself cannot be parsed.
std::vector<Problem> validate_json(const nlohmann::json& document, const nlohmann::json& schema,
                                   const std::string& file, const std::string& base_pointer = "");

/// An embedded schema by file name ("experiment.schema.json").
/// @throws std::out_of_range when there is no such schema.
const nlohmann::json& builtin_schema(const std::string& name);

/// Whether a schema of that file name is built in.
bool has_builtin_schema(const std::string& name);

/// Appends one reference token to a JSON pointer, escaping "~" and "/" (RFC 6901).
std::string append_pointer(const std::string& pointer, const std::string& token);

/// Appends an array index to a JSON pointer.
std::string append_pointer(const std::string& pointer, std::size_t index);

/// Fills the "default" values of the schema's "properties" into an object, recursively into
/// nested objects whose schema has "properties" (local "$ref"s are followed). Values already
/// present are kept. Non-objects are returned unchanged.
nlohmann::json fill_schema_defaults(const nlohmann::json& document, const nlohmann::json& schema);

}  // namespace morphodev
