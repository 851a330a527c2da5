/// @file
/// development.growth: one morphology parameter goes linearly from a start value to an end
/// value, reaching it at generation N, then stays (the study's leg growth, 0 -> 0.075 m).

#include <string>

#include "morphodev/plugin.hpp"
#include "morphodev/schedule.hpp"

namespace {

/// The parameters schema: LinearDevelopment's keys with this plugin's defaults.
const char* schema() {
  static const std::string text = morphodev::linear_development_schema(
      {"development.growth parameters", "leg_extension",
       "Name of the robot's morphology parameter that grows", 0.0,
       "Value at generation 0 (robot file units, metres for leg_extension)", 0.075});
  return text.c_str();
}

/// value(g) = start + (end - start) * min(g / N, 1) for one named morphology parameter.
class Growth final : public morphodev::LinearDevelopment {
 public:
  using LinearDevelopment::LinearDevelopment;
};

}  // namespace

MORPHODEV_REGISTER_PLUGIN(Growth, "development.growth", "1.0.0", schema(),
                          "A morphology parameter grows linearly from start to end by generation "
                          "N, then stays (default leg_extension 0 -> 0.075 m by generation 60)")
