/// @file
/// development.growth: one morphology parameter goes linearly from a start value to an end
/// value, reaching it at generation N, then stays (the study's leg growth, 0 -> 0.075 m).

#include "morphodev/plugin.hpp"
#include "morphodev/schedule.hpp"

namespace {

constexpr const char* kGrowthSchema = R"json({
  "$schema": "http://json-schema.org/draft-07/schema#",
  "title": "development.growth parameters",
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "parameter": {
      "type": "string",
      "minLength": 1,
      "default": "leg_extension",
      "description": "Name of the robot's morphology parameter that grows"
    },
    "start": {
      "type": "number",
      "default": 0.0,
      "description": "Value at generation 0 (robot file units, metres for leg_extension)"
    },
    "end": {
      "type": "number",
      "default": 0.075,
      "description": "Value reached at generation N and kept after"
    },
    "generations": {
      "type": "integer",
      "minimum": 0,
      "maximum": 1000000000,
      "default": 60,
      "description": "N, the generation at which the end value is reached (0: end from the start)"
    }
  }
})json";

/// value(g) = start + (end - start) * min(g / N, 1) for one named morphology parameter.
class Growth final : public morphodev::LinearDevelopment {
 public:
  using LinearDevelopment::LinearDevelopment;
};

}  // namespace

MORPHODEV_REGISTER_PLUGIN(Growth, "development.growth", "1.0.0", kGrowthSchema,
                          "A morphology parameter grows linearly from start to end by generation "
                          "N, then stays (default leg_extension 0 -> 0.075 m by generation 60)")
