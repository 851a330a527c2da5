#include "io/schema_walker.hpp"

#include <regex>

namespace morphodev::detail {
namespace {

using nlohmann::json;

void expand(const json& root, const json& node, int depth, std::vector<const json*>* out) {
  if (!node.is_object() || depth > 32) return;
  const auto ref = node.find("$ref");
  if (ref != node.end() && ref->is_string()) {
    const std::string target = ref->get<std::string>();
    if (target.rfind('#', 0) == 0) {
      try {
        const json::json_pointer pointer(target.substr(1));
        if (root.contains(pointer)) expand(root, root.at(pointer), depth + 1, out);
      } catch (const json::exception&) {
      }
    }
  }
  out->push_back(&node);
  for (const char* combinator : {"allOf", "anyOf", "oneOf"}) {
    const auto branches = node.find(combinator);
    if (branches == node.end() || !branches->is_array()) continue;
    for (const json& branch : *branches) expand(root, branch, depth + 1, out);
  }
  for (const char* branch : {"then", "else"}) {
    const auto found = node.find(branch);
    if (found != node.end()) expand(root, *found, depth + 1, out);
  }
}

}  // namespace

std::vector<const json*> expand_schema(const json& root, const json& schema) {
  std::vector<const json*> out;
  expand(root, schema, 0, &out);
  return out;
}

std::vector<const json*> child_schemas(const json& schema, const json& value,
                                       const std::string& token) {
  std::vector<const json*> out;
  if (!schema.is_object()) return out;
  if (value.is_object()) {
    const auto properties = schema.find("properties");
    if (properties != schema.end() && properties->is_object() && properties->contains(token)) {
      out.push_back(&properties->at(token));
    }
    const auto patterns = schema.find("patternProperties");
    if (patterns != schema.end() && patterns->is_object()) {
      for (const auto& item : patterns->items()) {
        try {
          if (std::regex_search(token, std::regex(item.key()))) out.push_back(&item.value());
        } catch (const std::regex_error&) {
        }
      }
    }
    const auto additional = schema.find("additionalProperties");
    if (out.empty() && additional != schema.end()) out.push_back(&*additional);
  } else if (value.is_array()) {
    const auto items = schema.find("items");
    if (items == schema.end()) return out;
    if (!items->is_array()) {
      out.push_back(&*items);
      return out;
    }
    std::size_t index = 0;
    try {
      index = std::stoul(token);
    } catch (const std::exception&) {
      return out;
    }
    const auto additional = schema.find("additionalItems");
    if (index < items->size()) {
      out.push_back(&(*items)[index]);
    } else if (additional != schema.end()) {
      out.push_back(&*additional);
    }
  }
  return out;
}

json fill_defaults(const json& document, const json& schema, const json& root) {
  if (!document.is_object()) return document;
  json result = document;
  for (const json* node : expand_schema(root, schema)) {
    const auto properties = node->find("properties");
    if (properties == node->end() || !properties->is_object()) continue;
    for (const auto& item : properties->items()) {
      if (!result.contains(item.key())) {
        for (const json* property : expand_schema(root, item.value())) {
          const auto value = property->find("default");
          if (value != property->end()) {
            result[item.key()] = *value;
            break;
          }
        }
      }
      if (result.contains(item.key()) && result[item.key()].is_object()) {
        result[item.key()] = fill_defaults(result[item.key()], item.value(), root);
      }
    }
  }
  return result;
}

}  // namespace morphodev::detail
