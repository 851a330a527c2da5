#pragma once

/// @file
/// The parsed form of a robot file (internal to core/src/robot).

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphodev/errors.hpp"
#include "morphodev/robot_model.hpp"

namespace morphodev {

/// One joint of the file, with body indices into RobotModel::Data::bodies.
struct RobotJointSpec {
  /// Joint as it will appear in the instance (reference pose, robot frame, no start height).
  JointInstance joint;
  /// Limits from the file (relative to the reference pose).
  double lower = 0.0;
  /// Limits from the file (relative to the reference pose).
  double upper = 0.0;
  /// The controller's nominal target range (default: the limits), before any scaling.
  double target_lower = 0.0;
  /// Upper end of the nominal target range.
  double target_upper = 0.0;
  /// Locked (or held) position from the file.
  double locked_position = 0.0;
};

struct RobotModel::Data {
  std::string name;
  std::string file;
  nlohmann::json document;
  double start_height = 0.0;
  /// Bodies at the reference pose in the robot frame; index 0 is the root.
  std::vector<BodyInstance> bodies;
  std::vector<RobotJointSpec> joints;
  /// Joint indices, parents before children.
  std::vector<int> joint_order;
  /// Joint indices in controller output order.
  std::vector<int> controlled;
  BodyPoint tracked_point;
  std::vector<MorphologyParameterSpec> parameters;
  /// Whether the robot's bodies collide with each other.
  bool self_collision = false;
  /// Pairs (new body indices, first < second) that never collide.
  std::vector<std::pair<int, int>> collision_exclusions;
};

/// Builds the parsed robot from a document that passed the schema. Appends every semantic
/// problem found; the result is meaningful only when none was added.
RobotModel::Data parse_robot(const nlohmann::json& document, const std::string& file,
                             std::vector<Problem>* problems);

}  // namespace morphodev
