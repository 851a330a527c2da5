#include "morphodev/io/json_schema.hpp"

#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "io/embedded_schemas.hpp"
#include "io/schema_walker.hpp"
#include "morphodev/io/number_text.hpp"

namespace morphodev {
namespace {

using nlohmann::json;

/// A parsed schema, kept with its JSON for the walker.
struct CompiledSchema {
  json document;
  valijson::Schema schema;
};

/// Parses a schema once per distinct text; safe from any thread.
std::shared_ptr<const CompiledSchema> compiled(const json& schema) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const CompiledSchema>> cache;
  const std::string key = schema.dump();
  {
    const std::lock_guard<std::mutex> lock(mutex);
    const auto found = cache.find(key);
    if (found != cache.end()) return found->second;
  }
  auto entry = std::make_shared<CompiledSchema>();
  entry->document = schema;
  try {
    valijson::SchemaParser parser(valijson::SchemaParser::kDraft7);
    valijson::adapters::NlohmannJsonAdapter adapter(entry->document);
    parser.populateSchema(adapter, entry->schema);
  } catch (const std::exception& e) {
    throw InputError("<schema>", "", std::string("the JSON Schema cannot be used: ") + e.what());
  }
  const std::lock_guard<std::mutex> lock(mutex);
  return cache.emplace(key, std::move(entry)).first->second;
}

std::string format_value(const json& value) {
  if (value.is_number()) return number_text(value.get<double>());
  return value.dump();
}

/// "a string", "an object", ...
std::string with_article(const std::string& type) {
  const bool vowel = !type.empty() && std::string("aeiou").find(type[0]) != std::string::npos;
  return (vowel ? "an " : "a ") + type;
}

std::string type_of(const json& value) {
  switch (value.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "boolean";
    case json::value_t::object:
      return "object";
    case json::value_t::array:
      return "array";
    case json::value_t::string:
      return "string";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
      return "integer";
    default:
      return "number";
  }
}

bool starts_with(const std::string& text, const std::string& prefix) {
  return text.rfind(prefix, 0) == 0;
}

/// The text between the first pair of single quotes after `from`.
std::string quoted(const std::string& text, std::size_t from = 0) {
  const std::size_t open = text.find('\'', from);
  if (open == std::string::npos) return "";
  const std::size_t close = text.rfind('\'');
  if (close <= open) return "";
  return text.substr(open + 1, close - open - 1);
}

/// The number at the end of a valijson message ("... than or equal to 0.000000").
std::string trailing_number(const std::string& text) {
  const std::size_t space = text.find_last_of(' ');
  try {
    return number_text(std::stod(text.substr(space + 1)));
  } catch (const std::exception&) {
    return text.substr(space + 1);
  }
}

/// A keyword's value in the first candidate that has it, or nullptr.
const json* keyword(const std::vector<const json*>& candidates, const std::string& name) {
  for (const json* node : candidates) {
    const auto found = node->find(name);
    if (found != node->end()) return &*found;
  }
  return nullptr;
}

/// Turns valijson's context (["<root>", "[key]", "[0]"]) into reference tokens.
std::vector<std::string> tokens_of(const std::vector<std::string>& context) {
  std::vector<std::string> tokens;
  for (std::size_t i = 1; i < context.size(); ++i) {
    const std::string& part = context[i];
    tokens.push_back(part.size() >= 2 ? part.substr(1, part.size() - 2) : part);
  }
  return tokens;
}

/// Walks the document along tokens; nullptr when a token does not exist.
const json* value_at(const json& document, const std::vector<std::string>& tokens) {
  const json* node = &document;
  for (const std::string& token : tokens) {
    if (node->is_object()) {
      const auto found = node->find(token);
      if (found == node->end()) return nullptr;
      node = &*found;
    } else if (node->is_array()) {
      std::size_t index = 0;
      try {
        index = static_cast<std::size_t>(std::stoul(token));
      } catch (const std::exception&) {
        return nullptr;
      }
      if (index >= node->size()) return nullptr;
      node = &(*node)[index];
    } else {
      return nullptr;
    }
  }
  return node;
}

std::string pointer_of(const std::string& base, const std::vector<std::string>& tokens) {
  std::string pointer = base;
  for (const std::string& token : tokens) pointer = append_pointer(pointer, token);
  return pointer;
}

/// Keys an object's schemas accept, for unknown-key messages; empty when any key is accepted.
std::vector<std::string> unknown_keys(const json& object, const std::vector<const json*>& schemas,
                                      std::set<std::string>* allowed) {
  std::vector<std::string> unknown;
  std::vector<std::regex> patterns;
  for (const json* node : schemas) {
    const auto additional = node->find("additionalProperties");
    if (additional != node->end() && !(additional->is_boolean() && !additional->get<bool>())) {
      return {};
    }
    const auto properties = node->find("properties");
    if (properties != node->end() && properties->is_object()) {
      for (const auto& item : properties->items()) allowed->insert(item.key());
    }
    const auto pattern_properties = node->find("patternProperties");
    if (pattern_properties != node->end() && pattern_properties->is_object()) {
      for (const auto& item : pattern_properties->items()) patterns.emplace_back(item.key());
    }
  }
  for (const auto& item : object.items()) {
    if (allowed->count(item.key()) != 0) continue;
    bool matched = false;
    for (const std::regex& pattern : patterns)
      matched = matched || std::regex_search(item.key(), pattern);
    if (!matched) unknown.push_back(item.key());
  }
  return unknown;
}

std::string join_keys(const std::set<std::string>& keys) {
  std::string text;
  for (const std::string& key : keys) text += (text.empty() ? "" : ", ") + key;
  return text;
}

/// valijson summaries that only repeat a nested error.
bool is_summary(const std::string& message) {
  static const char* const kSummaries[] = {
      "Failed to validate against schema associated with property name",
      "Failed to validate item #",
      "Failed to validate against additional properties schema",
      "Failed to validate against child schema",
      "Failed to validate against schema associated with pattern",
      "Failed to validate against a conditional schema",
      "Failed to validate against dependent schema",
      "Cannot validate item #",
  };
  for (const char* summary : kSummaries) {
    if (starts_with(message, summary)) return true;
  }
  return false;
}

/// Translates one valijson error into plain-word problems.
void translate(const valijson::ValidationResults::Error& error, const json& document,
               const json& schema, const std::string& file, const std::string& base,
               std::vector<Problem>* out) {
  const std::string& text = error.description;
  if (is_summary(text)) return;
  const std::vector<std::string> tokens = tokens_of(error.context);
  const std::string pointer = pointer_of(base, tokens);
  const json* value = value_at(document, tokens);
  const std::vector<const json*> schemas = detail::subschemas_at(schema, document, tokens);
  auto add = [&](const std::string& where, const std::string& message) {
    out->push_back(Problem{file, where, message});
  };

  if (starts_with(text, "Missing required property")) {
    add(pointer, "missing required key \"" + quoted(text) + "\"");
  } else if (starts_with(text, "Object contains a property")) {
    std::set<std::string> allowed;
    std::vector<std::string> unknown;
    if (value != nullptr && value->is_object()) unknown = unknown_keys(*value, schemas, &allowed);
    if (unknown.empty()) unknown.push_back(quoted(text, text.find("constraints:")));
    const std::string hint =
        allowed.empty() ? "" : " (expected one of: " + join_keys(allowed) + ")";
    for (const std::string& key : unknown) {
      add(append_pointer(pointer, key), "unknown key \"" + key + "\"" + hint);
    }
  } else if (starts_with(text, "Value type not permitted")) {
    std::string expected;
    if (const json* type = keyword(schemas, "type")) {
      const json types = type->is_array() ? *type : json::array({*type});
      for (std::size_t i = 0; i < types.size(); ++i) {
        if (!types[i].is_string()) continue;
        expected += (expected.empty() ? "" : " or ") + with_article(types[i].get<std::string>());
      }
    }
    const std::string got = value != nullptr ? with_article(type_of(*value)) : "another type";
    add(pointer,
        expected.empty() ? "wrong type: got " + got : "expected " + expected + ", got " + got);
  } else if (starts_with(text, "Expected number greater than or equal to")) {
    const json* bound = keyword(schemas, "minimum");
    add(pointer, "must be >= " + (bound ? format_value(*bound) : trailing_number(text)));
  } else if (starts_with(text, "Expected number greater than")) {
    const json* bound = keyword(schemas, "exclusiveMinimum");
    add(pointer, "must be > " + (bound ? format_value(*bound) : trailing_number(text)));
  } else if (starts_with(text, "Expected number less than or equal to")) {
    const json* bound = keyword(schemas, "maximum");
    add(pointer, "must be <= " + (bound ? format_value(*bound) : trailing_number(text)));
  } else if (starts_with(text, "Expected number less than")) {
    const json* bound = keyword(schemas, "exclusiveMaximum");
    add(pointer, "must be < " + (bound ? format_value(*bound) : trailing_number(text)));
  } else if (starts_with(text, "Failed to match against any enum values")) {
    const json* values = keyword(schemas, "enum");
    std::string list;
    if (values != nullptr && values->is_array()) {
      for (const json& item : *values) list += (list.empty() ? "" : ", ") + item.dump();
    }
    add(pointer, list.empty() ? "not one of the allowed values" : "expected one of " + list);
  } else if (starts_with(text, "Failed to match expected value set by 'const'")) {
    const json* constant = keyword(schemas, "const");
    add(pointer, constant ? "expected " + constant->dump() : "not the required value");
  } else if (starts_with(text, "Array should contain no fewer than")) {
    const json* bound = keyword(schemas, "minItems");
    add(pointer,
        "must have at least " + (bound ? bound->dump() : trailing_number(text)) + " items");
  } else if (starts_with(text, "Array should contain no more than")) {
    const json* bound = keyword(schemas, "maxItems");
    add(pointer, "must have at most " + (bound ? bound->dump() : trailing_number(text)) + " items");
  } else if (starts_with(text, "String should be no fewer than")) {
    const json* bound = keyword(schemas, "minLength");
    const std::string n = bound ? bound->dump() : "1";
    add(pointer, n == "1" ? "must not be empty" : "must be at least " + n + " characters long");
  } else if (starts_with(text, "String should be no more than")) {
    const json* bound = keyword(schemas, "maxLength");
    add(pointer,
        "must be at most " + (bound ? bound->dump() : std::string("?")) + " characters long");
  } else if (starts_with(text, "Object should have no fewer than")) {
    const json* bound = keyword(schemas, "minProperties");
    add(pointer, "must have at least " + (bound ? bound->dump() : std::string("1")) + " keys");
  } else if (starts_with(text, "Object should have no more than")) {
    const json* bound = keyword(schemas, "maxProperties");
    add(pointer, "must have at most " + (bound ? bound->dump() : std::string("?")) + " keys");
  } else if (starts_with(text, "Failed to match regex")) {
    const json* pattern = keyword(schemas, "pattern");
    add(pointer,
        pattern ? "must match the pattern " + pattern->dump() : "does not match the pattern");
  } else if (starts_with(text, "Value should be a multiple of")) {
    const json* divisor = keyword(schemas, "multipleOf");
    add(pointer,
        "must be a multiple of " + (divisor ? format_value(*divisor) : trailing_number(text)));
  } else if (starts_with(text, "Elements at indexes")) {
    add(pointer, "items must be unique");
  } else if (starts_with(text, "Failed to validate against any schemas allowed by anyOf") ||
             starts_with(text, "Failed to validate against any child schemas allowed by oneOf")) {
    add(pointer, "does not match any of the allowed forms");
  } else if (starts_with(text, "Failed to validate against exactly one child schema")) {
    add(pointer, "matches more than one of the allowed forms");
  } else if (starts_with(text, "Target should not validate")) {
    add(pointer, "matches a form that is not allowed");
  } else {
    add(pointer, text);
  }
}

/// Drops anyOf/oneOf summaries when a more precise problem sits at or below the same place.
std::vector<Problem> tidy(std::vector<Problem> problems) {
  std::vector<Problem> kept;
  std::set<std::pair<std::string, std::string>> seen;
  for (const Problem& problem : problems) {
    if (problem.message == "does not match any of the allowed forms") {
      bool precise = false;
      for (const Problem& other : problems) {
        precise = precise || (&other != &problem && other.message != problem.message &&
                              starts_with(other.pointer, problem.pointer));
      }
      if (precise) continue;
    }
    if (seen.emplace(problem.pointer, problem.message).second) kept.push_back(problem);
  }
  return kept;
}

}  // namespace

std::string append_pointer(const std::string& pointer, const std::string& token) {
  std::string escaped;
  for (const char c : token) {
    if (c == '~') {
      escaped += "~0";
    } else if (c == '/') {
      escaped += "~1";
    } else {
      escaped += c;
    }
  }
  return pointer + "/" + escaped;
}

std::string append_pointer(const std::string& pointer, std::size_t index) {
  return pointer + "/" + std::to_string(index);
}

std::vector<Problem> validate_json(const json& document, const json& schema,
                                   const std::string& file, const std::string& base_pointer) {
  if (!base_pointer.empty() && base_pointer[0] != '/') {
    throw std::invalid_argument(
        "validate_json: base_pointer must be empty or start with '/', got \"" + base_pointer +
        "\"");
  }
  if (!schema.is_object() && !schema.is_boolean()) {
    throw std::invalid_argument("validate_json: a JSON Schema is an object or a boolean");
  }
  const std::shared_ptr<const CompiledSchema> entry = compiled(schema);
  valijson::Validator validator(valijson::Validator::kStrongTypes);
  valijson::adapters::NlohmannJsonAdapter adapter(document);
  valijson::ValidationResults results;
  if (validator.validate(entry->schema, adapter, &results)) return {};
  std::vector<Problem> problems;
  valijson::ValidationResults::Error error;
  while (results.popError(error)) {
    translate(error, document, entry->document, file, base_pointer, &problems);
  }
  return tidy(std::move(problems));
}

const json& builtin_schema(const std::string& name) {
  static const std::map<std::string, json> parsed = [] {
    std::map<std::string, json> schemas;
    for (const auto& [file, text] : embedded_schemas()) schemas.emplace(file, json::parse(text));
    return schemas;
  }();
  const auto found = parsed.find(name);
  if (found == parsed.end()) throw std::out_of_range("no built-in schema named " + name);
  return found->second;
}

bool has_builtin_schema(const std::string& name) {
  return embedded_schemas().count(name) != 0;
}

json fill_schema_defaults(const json& document, const json& schema) {
  return detail::fill_defaults(document, schema, schema);
}

}  // namespace morphodev
