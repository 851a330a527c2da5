#pragma once

/// @file
/// The study's quadruped as a RobotInstance built by hand (same numbers as
/// experiments/robots/quadruped_8dof.json), so the Simbody tests need no robot model.

#include <cmath>
#include <string>

#include "morphodev/robot_instance.hpp"

namespace morphodev::simbody::testing {

/// The 13-body quadruped with every leg extended by `extension` (0 to 0.075 m).
/// A box body at a position.
inline BodyInstance fixture_body(const std::string& name, Vec3 size, double mass, Vec3 position) {
  BodyInstance b;
  b.name = name;
  b.size = size;
  b.mass = mass;
  b.pose.position = position;
  return b;
}

/// A joint between two bodies.
inline JointInstance fixture_joint(const std::string& name, JointType type, int parent, int child,
                                   Vec3 anchor, Vec3 axis, double lower, double upper, bool locked,
                                   ServoInstance servo) {
  JointInstance j;
  j.name = name;
  j.type = type;
  j.parent = parent;
  j.child = child;
  j.anchor = anchor;
  j.axis = axis;
  j.lower = lower;
  j.upper = upper;
  j.locked = locked;
  j.servo = servo;
  return j;
}

inline RobotInstance quadruped(double extension) {
  const double pi = std::acos(-1.0);
  const double z0 = 0.105 + extension;
  RobotInstance robot;
  robot.name = "quadruped_8dof";
  robot.bodies.push_back(fixture_body("torso", {0.30, 0.15, 0.01}, 2.0, {0, 0, z0}));
  const ServoInstance servo{50.0, 2.0, 15.0};
  const int limbs[] = {0, 1, 3, 4};
  for (int limb : limbs) {
    const double x = (limb == 0 || limb == 3) ? 0.125 : -0.125;
    const double s = limb < 3 ? 1.0 : -1.0;
    const std::string id = std::to_string(limb);
    const int arm = static_cast<int>(robot.bodies.size());
    robot.bodies.push_back(
        fixture_body("arm" + id, {0.025, 0.05, 0.005}, 0.25, {x, s * 0.100, z0}));
    robot.bodies.push_back(fixture_body(
        "leg" + id, {0.025, 0.005, 0.05}, 0.25, {x, s * 0.125, z0 - 0.025}));
    robot.bodies.push_back(fixture_body("foot" + id, {0.025, 0.005, 0.05}, 0.25, {x, s * 0.125, z0 - 0.075 - extension}));
    JointInstance arm_joint = fixture_joint("arm_joint" + id,
                            JointType::kRevolute,
                            0,
                            arm,
                            {x, s * 0.075, z0},
                            {0, 0, 1},
                            -pi / 2,
                            pi / 2,
                            false,
                            servo);
    JointInstance leg_joint = fixture_joint("leg_joint" + id,
                            JointType::kRevolute,
                            arm,
                            arm + 1,
                            {x, s * 0.125, z0},
                            {1, 0, 0},
                            -pi / 2,
                            pi / 2,
                            false,
                            servo);
    JointInstance foot_joint = fixture_joint("extension" + id, JointType::kPrismatic,     arm + 1,
                             arm + 2,          {x, s * 0.125, z0 - 0.05}, {0, 0, -1},
                             -extension,       0.075 - extension,         true,
                             ServoInstance{});
    robot.joints.push_back(arm_joint);
    robot.controlled.push_back(
        TargetRange{static_cast<int>(robot.joints.size()) - 1, -pi / 2, pi / 2});
    robot.joints.push_back(leg_joint);
    robot.controlled.push_back(
        TargetRange{static_cast<int>(robot.joints.size()) - 1, -pi / 2, pi / 2});
    robot.joints.push_back(foot_joint);
  }
  robot.tracked_point = BodyPoint{0, {0.15, 0.0, 0.0}};
  return robot;
}

}  // namespace morphodev::simbody::testing
