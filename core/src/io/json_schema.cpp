#include "morphodev/io/json_schema.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <stdexcept>
#include <utility>

#include <valijson/adapters/nlohmann_json_adapter.hpp>
#include <valijson/schema.hpp>
#include <valijson/schema_parser.hpp>
#include <valijson/validation_results.hpp>
#include <valijson/validator.hpp>

#include "io/embedded_schemas.hpp"
#include "io/schema_check.hpp"
#include "io/schema_walker.hpp"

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

/// Whether the place `inner` lies strictly inside the place `outer`.
bool inside(const std::vector<std::string>& inner, const std::vector<std::string>& outer) {
  return inner.size() > outer.size() && std::equal(outer.begin(), outer.end(), inner.begin());
}

/// Plain-word problems at the places where valijson found the document failing: what the value
/// there breaks of the schemas that apply to it, worked out from the schema and the value. A
/// failing place with nothing below it and no keyword broken that this checks gets a generic
/// problem naming the unchecked keyword, or, for a failure nothing here explains, valijson's own
/// description.
std::vector<Problem> describe(const valijson::ValidationResults& results, const json& document,
                              const json& schema, const std::string& file,
                              const std::string& base) {
  // Each place once, where valijson last reported it: an object's own problems come after its
  // members'.
  std::vector<std::pair<std::vector<std::string>, std::string>> places;  // tokens, description
  for (const valijson::ValidationResults::Error& error : results) {
    std::vector<std::string> tokens = tokens_of(error.context);
    const auto same = [&tokens](const auto& place) { return place.first == tokens; };
    const auto found = std::find_if(places.begin(), places.end(), same);
    const std::string description = found == places.end() ? error.description : found->second;
    if (found != places.end()) places.erase(found);
    places.emplace_back(std::move(tokens), description);
  }
  std::vector<Problem> problems;
  for (const auto& [tokens, description] : places) {
    const std::string pointer = pointer_of(base, tokens);
    const std::size_t before = problems.size();
    std::vector<std::string> unchecked;
    const json* value = value_at(document, tokens);
    if (value != nullptr) {
      for (const json* node : detail::applied_schemas(schema, document, tokens)) {
        for (const detail::KeywordProblem& p :
             detail::keyword_problems(schema, *node, *value, &unchecked)) {
          problems.push_back(
              Problem{file, p.key.empty() ? pointer : append_pointer(pointer, p.key), p.message});
        }
      }
    }
    if (problems.size() > before) continue;
    bool inner = false;
    for (const auto& other : places) inner = inner || inside(other.first, tokens);
    if (inner) continue;
    std::string keywords;
    for (const std::string& k : unchecked)
      keywords += (keywords.empty() ? "\"" : ", \"") + k + "\"";
    problems.push_back(Problem{file, pointer,
                               keywords.empty() ? "does not match the schema: " + description
                                                : "does not satisfy the schema's " + keywords});
  }
  return problems;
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
                              other.pointer.rfind(problem.pointer, 0) == 0);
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
  std::vector<Problem> problems = describe(results, document, entry->document, file, base_pointer);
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
