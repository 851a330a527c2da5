#pragma once

/// @file
/// Helpers shared by the robot tests.

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "morphodev/robot_model.hpp"

namespace robot_test {

/// The first quadruped (experiments/robots/quadruped_8dof_v0.json), whose geometry these tests pin.
inline const morphodev::RobotModel& quadruped() {
  static const morphodev::RobotModel model = morphodev::RobotModel::load(
      std::string(MORPHODEV_SOURCE_DIR) + "/experiments/robots/quadruped_8dof_v0.json");
  return model;
}

/// Index of a body by name, or -1.
inline int body_index(const morphodev::RobotInstance& robot, const std::string& name) {
  for (std::size_t i = 0; i < robot.bodies.size(); ++i) {
    if (robot.bodies[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

/// Index of a joint by name, or -1.
inline int joint_index(const morphodev::RobotInstance& robot, const std::string& name) {
  for (std::size_t i = 0; i < robot.joints.size(); ++i) {
    if (robot.joints[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

/// A two-body robot: "base" and "link" joined by joint "j" (type given), link at (1, 0, 0).
inline nlohmann::json two_body_robot(const std::string& type) {
  return nlohmann::json::parse(R"({
    "name": "pair", "start_height": 0.5,
    "actuator_defaults": {"type": "servo", "gain": 10, "max_torque": 1, "max_force": 5, "max_speed": 2},
    "bodies": [
      {"name": "link", "size": [0.1, 0.1, 0.1], "mass": 1, "position": [1, 0, 0]},
      {"name": "base", "size": [0.2, 0.2, 0.2], "mass": 2, "position": [0, 0, 0]},
      {"name": "tip", "size": [0.1, 0.1, 0.1], "mass": 1, "position": [2, 0, 0]}
    ],
    "joints": [
      {"name": "j", "type": ")" +
                               type + R"(", "parent": "base", "child": "link", "anchor": [0, 0, 0],
       "axis": [0, 0, 2], "limits": {"lower": -2, "upper": 2}, "locked": true},
      {"name": "k", "type": "revolute", "parent": "link", "child": "tip", "anchor": [1.5, 0, 0],
       "axis": [0, 1, 0], "limits": {"lower": -1, "upper": 1}}
    ],
    "controlled_joints": ["k"],
    "tracked_point": {"body": "tip", "offset": [0.05, 0, 0]},
    "morphology_parameters": [
      {"name": "p", "default": 0, "min": -2, "max": 2, "effects": [{"kind": "locked_position", "joints": ["j"]}]}
    ]
  })");
}

/// Whether two numbers agree to 1e-12.
inline bool near(double a, double b) {
  return std::abs(a - b) < 1e-12;
}

}  // namespace robot_test
