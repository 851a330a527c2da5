#pragma once

/// @file
/// Checks a value against a JSON Schema's keywords and says what it breaks in plain words, from
/// the schema and the value alone (internal). valijson finds where a document fails; this says
/// what is wrong there.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace morphodev::detail {

/// One broken keyword at a place.
struct KeywordProblem {
  /// The object key the problem is about ("unknown key"), or empty for the value itself.
  std::string key;
  /// What was expected, e.g. "must be >= 0".
  std::string message;
};

/// The schema nodes whose own keywords hold for the value at `tokens` of `document`, as a draft 7
/// validator applies them: a "$ref" stands for its target (its siblings ignored), allOf branches
/// hold, anyOf/oneOf branches only when the value matches none of them (their failures are the
/// reasons), "then" or "else" by whether the value matches "if", "not" never. Empty when the
/// place is not in the document.
std::vector<const nlohmann::json*> applied_schemas(const nlohmann::json& root,
                                                   const nlohmann::json& document,
                                                   const std::vector<std::string>& tokens);

/// What `value` breaks of the keywords of `node` itself (children are not entered), in the order
/// the keywords are checked. Keywords that validate but are not checked here (contains,
/// dependencies, propertyNames) are added to `unchecked` when present.
std::vector<KeywordProblem> keyword_problems(const nlohmann::json& root, const nlohmann::json& node,
                                             const nlohmann::json& value,
                                             std::vector<std::string>* unchecked);

}  // namespace morphodev::detail
