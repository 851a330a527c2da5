/// @file
/// development.none: no development, the final morphology from generation 0. The robot file's
/// defaults are the final morphology; `values` can pin named parameters to fixed values.

#include <utility>

#include "morphodev/plugin.hpp"
#include "morphodev/plugin_parameters.hpp"
#include "none_parameters.hpp"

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
  /// From parameters the registry validated and completed with the schema's defaults.
  explicit NoDevelopment(const nlohmann::json& resolved) {
    morphodev::none::NoneParameters p;
    morphodev::read_fields(resolved, p);
    values_ = std::move(p.values);
  }

  morphodev::MorphologyParameters at(const morphodev::DevelopmentClock& /*clock*/) const override {
    return values_;
  }

 private:
  morphodev::MorphologyParameters values_;
};

}  // namespace

MORPHODEV_REGISTER_PLUGIN(NoDevelopment, "development.none", "1.0.0", kNoneSchema,
                          "No development: the final morphology (the robot file's defaults, or "
                          "fixed values) from generation 0")
