/// @file
/// development.motion_range: the controlled joints' range scale goes linearly from a start
/// value to an end value by generation N, then stays (the study's motion-range liberation,
/// 0.5 -> 1.0, i.e. +-45 deg -> +-90 deg).

#include "morphodev/plugin.hpp"
#include "morphodev/schedule.hpp"

namespace {

constexpr const char* kMotionRangeSchema = R"json({
  "$schema": "http://json-schema.org/draft-07/schema#",
  "title": "development.motion_range parameters",
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "parameter": {
      "type": "string",
      "minLength": 1,
      "default": "motion_range_scale",
      "description": "Name of the robot's morphology parameter that scales the controlled joints' target ranges"
    },
    "start": {
      "type": "number",
      "default": 0.5,
      "description": "Value at generation 0 (0.5: half of each controlled joint's range)"
    },
    "end": {
      "type": "number",
      "default": 1.0,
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
class MotionRange final : public morphodev::LinearDevelopment {
 public:
  using LinearDevelopment::LinearDevelopment;
};

}  // namespace

MORPHODEV_REGISTER_PLUGIN(MotionRange, "development.motion_range", "1.0.0", kMotionRangeSchema,
                          "The controlled joints' range scale widens linearly from start to end by "
                          "generation N, then stays (default 0.5 -> 1.0 by generation 60)")
