/// @file
/// fitness.forward_distance: how far the robot's tracked point went along an axis. By default
/// the signed displacement from its first observation along +x; "final_coordinate" reports the
/// absolute final coordinate along the axis instead, as the study's code did (the head's x,
/// including its start offset).

#include <cmath>
#include <stdexcept>
#include <string>

#include "forward_distance_parameters.hpp"
#include "morphodev/plugin.hpp"
#include "morphodev/plugin_parameters.hpp"

namespace {

constexpr const char* kForwardDistanceSchema = R"json({
  "$schema": "http://json-schema.org/draft-07/schema#",
  "title": "fitness.forward_distance parameters",
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "axis": {
      "type": "array",
      "items": { "type": "number" },
      "minItems": 3,
      "maxItems": 3,
      "default": [1.0, 0.0, 0.0],
      "description": "World direction of travel that counts as forward (normalised; must not be zero)"
    },
    "mode": {
      "type": "string",
      "enum": ["displacement", "final_coordinate"],
      "default": "displacement",
      "description": "displacement: signed distance of the tracked point along the axis since its first observation; final_coordinate: its last coordinate along the axis (the study's measure)"
    }
  }
})json";

using morphodev::forward_distance::ForwardDistanceParameters;
using morphodev::forward_distance::Mode;

/// Parameters the registry validated and completed, with the axis normalised.
/// @throws std::invalid_argument for a zero axis (a rule the schema cannot state).
ForwardDistanceParameters read_parameters(const nlohmann::json& resolved) {
  ForwardDistanceParameters p;
  morphodev::read_fields(resolved, p);
  const double norm =
      std::sqrt(p.axis[0] * p.axis[0] + p.axis[1] * p.axis[1] + p.axis[2] * p.axis[2]);
  if (!(norm > 1e-12)) throw std::invalid_argument("/axis: expected a non-zero vector");
  for (double& c : p.axis) c /= norm;
  return p;
}

/// Projects the robot's tracked point on a unit axis.
class ForwardDistance final : public morphodev::FitnessFunction {
 public:
  explicit ForwardDistance(const nlohmann::json& resolved)
      : ForwardDistance(read_parameters(resolved)) {}

  void reset(const morphodev::RobotInstance& robot, const morphodev::Observation& first) override {
    const int body = robot.tracked_point.body;
    if (body < 0 || static_cast<std::size_t>(body) >= first.bodies.size()) {
      throw std::invalid_argument("fitness.forward_distance: the tracked body " +
                                  std::to_string(body) + " is not in the observation (" +
                                  std::to_string(first.bodies.size()) + " bodies)");
    }
    point_ = robot.tracked_point;
    started_ = true;
    start_ = project(first);
    current_ = start_;
  }

  void observe(const morphodev::Observation& observation) override {
    if (!started_) throw std::logic_error("fitness.forward_distance: observe() before reset()");
    if (!observation.sane) return;  // a broken state keeps the last sane value
    if (static_cast<std::size_t>(point_.body) >= observation.bodies.size()) {
      throw std::invalid_argument("fitness.forward_distance: observation lacks the tracked body");
    }
    const double coordinate = project(observation);
    if (std::isfinite(coordinate)) current_ = coordinate;
  }

  double value() const override {
    if (!started_) return 0.0;
    return mode_ == Mode::kDisplacement ? current_ - start_ : current_;
  }

 private:
  explicit ForwardDistance(const ForwardDistanceParameters& p) : axis_(p.axis), mode_(p.mode) {}

  double project(const morphodev::Observation& observation) const {
    const morphodev::Vec3 p = morphodev::world_point(observation, point_);
    return p[0] * axis_[0] + p[1] * axis_[1] + p[2] * axis_[2];
  }

  morphodev::Vec3 axis_;
  Mode mode_;
  morphodev::BodyPoint point_;
  bool started_ = false;
  double start_ = 0.0;
  double current_ = 0.0;
};

}  // namespace

MORPHODEV_REGISTER_PLUGIN(ForwardDistance, "fitness.forward_distance", "1.0.0",
                          kForwardDistanceSchema,
                          "Signed distance the tracked point travelled along an axis (default +x), "
                          "or its final coordinate along it as in the study's code")
