/// @file
/// development.none: no development, the final morphology from generation 0. The robot file's
/// defaults are the final morphology; `values` can pin named parameters to fixed values.

#include <cmath>
#include <stdexcept>

#include "morphodev/plugin.hpp"

namespace {

constexpr const char* kNoneSchema = R"json({
  "$schema": "http://json-schema.org/draft-07/schema#",
  "title": "development.none parameters",
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "values": {
      "type": "object",
      "additionalProperties": { "type": "number" },
      "default": {},
      "description": "Morphology parameters pinned to fixed values (name -> value) for the whole run; parameters not named keep the robot file's defaults"
    }
  }
})json";

/// The same morphology at every developmental time.
class NoDevelopment final : public morphodev::DevelopmentStrategy {
 public:
  explicit NoDevelopment(const nlohmann::json& params) : values_(read_values(params)) {}

  morphodev::MorphologyParameters at(const morphodev::DevelopmentClock& /*clock*/) const override {
    return values_;
  }

 private:
  static morphodev::MorphologyParameters read_values(const nlohmann::json& params) {
    if (!params.is_object()) throw std::invalid_argument("/: expected an object of parameters");
    morphodev::MorphologyParameters values;
    const auto it = params.find("values");
    if (it == params.end()) return values;
    if (!it->is_object()) {
      throw std::invalid_argument("/values: expected an object of parameter name -> number");
    }
    for (const auto& [name, value] : it->items()) {
      if (!value.is_number() || !std::isfinite(value.get<double>())) {
        const nlohmann::json::json_pointer pointer = nlohmann::json::json_pointer("/values") / name;
        throw std::invalid_argument(pointer.to_string() + ": expected a finite number");
      }
      values[name] = value.get<double>();
    }
    return values;
  }

  morphodev::MorphologyParameters values_;
};

}  // namespace

MORPHODEV_REGISTER_PLUGIN(NoDevelopment, "development.none", "1.0.0", kNoneSchema,
                          "No development: the final morphology (the robot file's defaults, or "
                          "fixed values) from generation 0")
