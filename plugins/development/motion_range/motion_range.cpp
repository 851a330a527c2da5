/// @file
/// development.motion_range: the controlled joints' range scale goes linearly from a start
/// value to an end value by generation N, then stays (the study's motion-range liberation,
/// 0.5 -> 1.0, i.e. +-45 deg -> +-90 deg).

#include <string>

#include "morphodev/plugin.hpp"
#include "morphodev/schedule.hpp"

namespace {

/// The parameters schema: LinearDevelopment's keys with this plugin's defaults.
const char* schema() {
  static const std::string text = morphodev::linear_development_schema(
      {"development.motion_range parameters", "motion_range_scale",
       "Name of the robot's morphology parameter that scales the controlled joints' target ranges",
       0.5, "Value at generation 0 (0.5: half of each controlled joint's range)", 1.0});
  return text.c_str();
}

/// value(g) = start + (end - start) * min(g / N, 1) for one named morphology parameter.
class MotionRange final : public morphodev::LinearDevelopment {
 public:
  using LinearDevelopment::LinearDevelopment;
};

}  // namespace

MORPHODEV_REGISTER_PLUGIN(MotionRange, "development.motion_range", "1.0.0", schema(),
                          "The controlled joints' range scale widens linearly from start to end by "
                          "generation N, then stays (default 0.5 -> 1.0 by generation 60)")
