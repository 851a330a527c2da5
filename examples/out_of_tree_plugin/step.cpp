/// @file
/// development.step: one morphology parameter keeps a first value until a given generation, then
/// switches to a second value for the rest of the run. An example of an out-of-tree plugin.

#include <cmath>
#include <stdexcept>
#include <string>

#include <morphodev/plugin.hpp>

namespace {

constexpr const char* kStepSchema = R"json({
  "$schema": "http://json-schema.org/draft-07/schema#",
  "title": "development.step parameters",
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "parameter": {
      "type": "string",
      "minLength": 1,
      "default": "leg_extension",
      "description": "Name of the robot's morphology parameter that switches"
    },
    "before": {
      "type": "number",
      "default": 0.0,
      "description": "Value before the switch generation"
    },
    "after": {
      "type": "number",
      "default": 0.075,
      "description": "Value from the switch generation on"
    },
    "generation": {
      "type": "integer",
      "minimum": 0,
      "default": 30,
      "description": "First generation that uses the after value"
    }
  }
})json";

/// value(g) = before for g < generation, after from then on.
class Step final : public morphodev::DevelopmentStrategy {
 public:
  /// Parameters arrive validated with defaults filled; the checks below guard direct use.
  explicit Step(const nlohmann::json& params)
      : parameter_(params.value("parameter", std::string("leg_extension"))),
        before_(params.value("before", 0.0)),
        after_(params.value("after", 0.075)),
        generation_(params.value("generation", 30)) {
    if (parameter_.empty()) throw std::invalid_argument("/parameter: expected a non-empty name");
    if (!std::isfinite(before_)) throw std::invalid_argument("/before: expected a finite number");
    if (!std::isfinite(after_)) throw std::invalid_argument("/after: expected a finite number");
    if (generation_ < 0) throw std::invalid_argument("/generation: expected an integer >= 0");
  }

  morphodev::MorphologyParameters at(const morphodev::DevelopmentClock& clock) const override {
    return {{parameter_, clock.generation < generation_ ? before_ : after_}};
  }

 private:
  std::string parameter_;
  double before_;
  double after_;
  int generation_;
};

}  // namespace

MORPHODEV_REGISTER_PLUGIN(Step, "development.step", "1.0.0", kStepSchema,
                          "A morphology parameter switches from one value to another at a "
                          "generation (out-of-tree example)")
