#include "io/schema_check.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <regex>
#include <set>

#include "io/schema_walker.hpp"
#include "morphodev/io/number_text.hpp"

namespace morphodev::detail {
namespace {

using nlohmann::json;

constexpr int kMaxDepth = 32;

/// The node a "$ref" chain ends at (draft 7: a "$ref" replaces its node); the node itself if it
/// has none or the reference is not local.
const json& resolved(const json& root, const json& node, int depth = 0) {
  if (!node.is_object() || depth > kMaxDepth) return node;
  const auto ref = node.find("$ref");
  if (ref == node.end() || !ref->is_string()) return node;
  const std::string target = ref->get<std::string>();
  if (target.rfind('#', 0) != 0) return node;
  try {
    const json::json_pointer pointer(target.substr(1));
    if (root.contains(pointer)) return resolved(root, root.at(pointer), depth + 1);
  } catch (const json::exception&) {
  }
  return node;
}

const json* find(const json& node, const char* keyword) {
  const auto found = node.find(keyword);
  return found == node.end() ? nullptr : &*found;
}

bool conforms(const json& root, const json& node, const json& value, int depth);

void applied(const json& root, const json& node, const json& value, int depth,
             std::vector<const json*>* out) {
  if (depth > kMaxDepth) return;
  const json& n = resolved(root, node);
  out->push_back(&n);
  if (!n.is_object()) return;
  const auto branches = [&](const char* keyword, bool only_if_none_matches) {
    const json* list = find(n, keyword);
    if (list == nullptr || !list->is_array()) return;
    if (only_if_none_matches) {
      for (const json& branch : *list) {
        if (conforms(root, branch, value, depth + 1)) return;
      }
    }
    for (const json& branch : *list) applied(root, branch, value, depth + 1, out);
  };
  branches("allOf", false);
  branches("anyOf", true);
  branches("oneOf", true);
  if (const json* condition = find(n, "if")) {
    const json* taken = find(n, conforms(root, *condition, value, depth + 1) ? "then" : "else");
    if (taken != nullptr) applied(root, *taken, value, depth + 1, out);
  }
}

/// Whether `value` matches `node`, children included (keywords keyword_problems does not check
/// count as matched).
bool conforms(const json& root, const json& node, const json& value, int depth) {
  if (depth > kMaxDepth) return true;
  std::vector<const json*> nodes;
  applied(root, node, value, depth, &nodes);
  for (const json* n : nodes) {
    std::vector<std::string> unchecked;
    if (!keyword_problems(root, *n, value, &unchecked).empty()) return false;
    if (!value.is_object() && !value.is_array()) continue;
    std::size_t index = 0;
    for (const auto& item : value.items()) {
      const std::string token = value.is_object() ? item.key() : std::to_string(index++);
      for (const json* child : child_schemas(*n, value, token)) {
        if (!conforms(root, *child, item.value(), depth + 1)) return false;
      }
    }
  }
  return true;
}

std::string bound_text(const json& value) {
  return value.is_number() ? number_text(value.get<double>()) : value.dump();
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

bool has_type(const json& value, const std::string& type) {
  if (type == "number") return value.is_number();
  return type == type_of(value);
}

/// Characters (UTF-8 code points) of a string.
std::size_t length_of(const std::string& text) {
  std::size_t n = 0;
  for (const char c : text) n += (static_cast<unsigned char>(c) & 0xC0) != 0x80 ? 1 : 0;
  return n;
}

bool is_multiple(const json& value, const json& divisor) {
  if (divisor.is_number_integer() && value.is_number_integer()) {
    const std::int64_t d = divisor.get<std::int64_t>();
    return d == 0 || value.get<std::int64_t>() % d == 0;
  }
  const double x = value.get<double>();
  return x == 0.0 || std::fabs(std::remainder(x, divisor.get<double>())) <=
                         std::numeric_limits<double>::epsilon();
}

/// Keys of an object that a node with "additionalProperties": false does not allow, and the keys
/// its "properties" name.
std::vector<std::string> unknown_keys(const json& node, const json& object,
                                      std::set<std::string>* allowed) {
  const json* additional = find(node, "additionalProperties");
  const json* properties = find(node, "properties");
  if (properties != nullptr && properties->is_object()) {
    for (const auto& item : properties->items()) allowed->insert(item.key());
  }
  std::vector<std::string> unknown;
  for (const auto& item : object.items()) {
    const std::vector<const json*> schemas = child_schemas(node, object, item.key());
    if (allowed->count(item.key()) == 0 && schemas.size() == 1 && schemas[0] == additional) {
      unknown.push_back(item.key());
    }
  }
  return unknown;
}

std::string join(const std::set<std::string>& keys) {
  std::string text;
  for (const std::string& key : keys) text += (text.empty() ? "" : ", ") + key;
  return text;
}

}  // namespace

std::vector<const json*> applied_schemas(const json& root, const json& document,
                                         const std::vector<std::string>& tokens) {
  std::vector<const json*> current;
  applied(root, root, document, 0, &current);
  const json* value = &document;
  for (const std::string& token : tokens) {
    const json* child = nullptr;
    if (value->is_object() && value->contains(token)) {
      child = &value->at(token);
    } else if (value->is_array()) {
      try {
        const std::size_t index = std::stoul(token);
        if (index < value->size()) child = &(*value)[index];
      } catch (const std::exception&) {
      }
    }
    if (child == nullptr) return {};
    std::vector<const json*> next;
    for (const json* node : current) {
      for (const json* schema : child_schemas(*node, *value, token)) {
        applied(root, *schema, *child, 0, &next);
      }
    }
    current = std::move(next);
    value = child;
  }
  return current;
}

std::vector<KeywordProblem> keyword_problems(const json& root, const json& node, const json& value,
                                             std::vector<std::string>* unchecked) {
  std::vector<KeywordProblem> out;
  const auto add = [&out](const std::string& message) { out.push_back({"", message}); };
  if (node.is_boolean()) {
    if (!node.get<bool>()) add("is not allowed here");
    return out;
  }
  if (!node.is_object()) return out;
  const auto matching = [&](const char* keyword) {
    int n = 0;
    for (const json& branch : node.at(keyword)) n += conforms(root, branch, value, 1) ? 1 : 0;
    return n;
  };
  const json* k = nullptr;
  if ((k = find(node, "anyOf")) && k->is_array() && matching("anyOf") == 0) {
    add("does not match any of the allowed forms");
  }
  if ((k = find(node, "const")) && value != *k) add("expected " + k->dump());
  for (const char* keyword : {"contains", "dependencies", "propertyNames"}) {
    if (find(node, keyword) != nullptr) unchecked->push_back(keyword);
  }
  if ((k = find(node, "enum")) && k->is_array()) {
    bool listed = false;
    std::string list;
    for (const json& item : *k) {
      listed = listed || item == value;
      list += (list.empty() ? "" : ", ") + item.dump();
    }
    if (!listed) add(list.empty() ? "not one of the allowed values" : "expected one of " + list);
  }
  const json* items = find(node, "items");
  if (value.is_array() && items != nullptr && items->is_array() &&
      (k = find(node, "additionalItems")) && k->is_boolean() && !k->get<bool>() &&
      value.size() > items->size()) {
    add("must have at most " + std::to_string(items->size()) + " items");
  }
  const bool number = value.is_number();
  const auto bound = [&](const char* relation, bool broken) {
    if (broken) add(std::string("must be ") + relation + " " + bound_text(*k));
  };
  if (number && (k = find(node, "exclusiveMaximum")) && k->is_number()) bound("<", value >= *k);
  if (number && (k = find(node, "maximum")) && k->is_number()) bound("<=", value > *k);
  if (value.is_array() && (k = find(node, "maxItems")) && value.size() > k->get<std::size_t>()) {
    add("must have at most " + k->dump() + " items");
  }
  if (value.is_string() && (k = find(node, "maxLength")) &&
      length_of(value.get<std::string>()) > k->get<std::size_t>()) {
    add("must be at most " + k->dump() + " characters long");
  }
  if (value.is_object() && (k = find(node, "maxProperties")) &&
      value.size() > k->get<std::size_t>()) {
    add("must have at most " + k->dump() + " keys");
  }
  if (number && (k = find(node, "exclusiveMinimum")) && k->is_number()) bound(">", value <= *k);
  if (number && (k = find(node, "minimum")) && k->is_number()) bound(">=", value < *k);
  if (value.is_array() && (k = find(node, "minItems")) && value.size() < k->get<std::size_t>()) {
    add("must have at least " + k->dump() + " items");
  }
  if (value.is_string() && (k = find(node, "minLength")) &&
      length_of(value.get<std::string>()) < k->get<std::size_t>()) {
    add(k->dump() == "1" ? "must not be empty"
                         : "must be at least " + k->dump() + " characters long");
  }
  if (value.is_object() && (k = find(node, "minProperties")) &&
      value.size() < k->get<std::size_t>()) {
    add("must have at least " + k->dump() + " keys");
  }
  if (number && (k = find(node, "multipleOf")) && k->is_number() && !is_multiple(value, *k)) {
    add("must be a multiple of " + bound_text(*k));
  }
  if ((k = find(node, "not")) && conforms(root, *k, value, 1)) {
    add("matches a form that is not allowed");
  }
  if ((k = find(node, "oneOf")) && k->is_array()) {
    const int n = matching("oneOf");
    if (n == 0) add("does not match any of the allowed forms");
    if (n > 1) add("matches more than one of the allowed forms");
  }
  if (value.is_string() && (k = find(node, "pattern")) && k->is_string()) {
    try {
      if (!std::regex_search(value.get<std::string>(), std::regex(k->get<std::string>()))) {
        add("must match the pattern " + k->dump());
      }
    } catch (const std::regex_error&) {
    }
  }
  if (value.is_object() && (k = find(node, "additionalProperties")) && k->is_boolean() &&
      !k->get<bool>()) {
    std::set<std::string> allowed;
    const std::vector<std::string> unknown = unknown_keys(node, value, &allowed);
    const std::string hint = allowed.empty() ? "" : " (expected one of: " + join(allowed) + ")";
    for (const std::string& key : unknown)
      out.push_back({key, "unknown key \"" + key + "\"" + hint});
  }
  if (value.is_object() && (k = find(node, "required")) && k->is_array()) {
    std::set<std::string> missing;  // in alphabetical order
    for (const json& key : *k) {
      if (key.is_string() && !value.contains(key.get<std::string>())) missing.insert(key);
    }
    for (const std::string& key : missing) add("missing required key \"" + key + "\"");
  }
  if ((k = find(node, "type"))) {
    const json types = k->is_array() ? *k : json::array({*k});
    bool allowed = false;
    std::string expected;
    for (const json& type : types) {
      if (!type.is_string()) continue;
      allowed = allowed || has_type(value, type.get<std::string>());
      expected += (expected.empty() ? "" : " or ") + with_article(type.get<std::string>());
    }
    if (!allowed && !expected.empty()) {
      add("expected " + expected + ", got " + with_article(type_of(value)));
    }
  }
  if (value.is_array() && (k = find(node, "uniqueItems")) && k->is_boolean() && k->get<bool>()) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      bool repeated = false;
      for (std::size_t j = i + 1; j < value.size(); ++j)
        repeated = repeated || value[i] == value[j];
      if (repeated) {
        add("items must be unique");
        break;
      }
    }
  }
  return out;
}

}  // namespace morphodev::detail
