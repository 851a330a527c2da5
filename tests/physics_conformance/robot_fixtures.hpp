#pragma once

/// @file
/// Robots built directly as RobotInstance values for the physics conformance suite.

#include <cmath>
#include <string>

#include "morphodev/robot_instance.hpp"

namespace morphodev::conformance {

/// pi.
inline constexpr double kPi = 3.14159265358979323846;

/// A box body.
inline BodyInstance box(const std::string& name, Vec3 size, double mass, Vec3 position) {
  BodyInstance b;
  b.name = name;
  b.size = size;
  b.mass = mass;
  b.pose.position = position;
  return b;
}

/// One box of size 0.2 x 0.2 x 0.1 m, 1 kg, resting on the ground, moving at velocity v.
inline RobotInstance sliding_box(Vec3 velocity) {
  RobotInstance r;
  r.name = "sliding_box";
  r.bodies.push_back(box("block", {0.2, 0.2, 0.1}, 1.0, {0.0, 0.0, 0.05}));
  r.bodies[0].initial_velocity = velocity;
  return r;
}

/// A heavy base (1 x 1 x 0.1 m, 20 kg) on the ground and an arm (0.2 x 0.02 x 0.02 m, 1 kg)
/// hinged to it at (0, 0, 0.3) about `axis`, its centre 0.1 m along +x from the anchor; the
/// arm does not touch the ground. The hinge is controlled (target range = limits).
inline RobotInstance hinged_arm(Vec3 axis, double lower, double upper, ServoInstance servo) {
  RobotInstance r;
  r.name = "hinged_arm";
  r.bodies.push_back(box("base", {1.0, 1.0, 0.1}, 20.0, {0.0, 0.0, 0.05}));
  r.bodies.push_back(box("arm", {0.2, 0.02, 0.02}, 1.0, {0.1, 0.0, 0.3}));
  r.bodies[1].collides_with_ground = false;
  JointInstance j;
  j.name = "hinge";
  j.type = JointType::kRevolute;
  j.parent = 0;
  j.child = 1;
  j.anchor = {0.0, 0.0, 0.3};
  j.axis = axis;
  j.lower = lower;
  j.upper = upper;
  j.servo = servo;
  r.joints.push_back(j);
  r.controlled.push_back(TargetRange{0, lower, upper});
  r.tracked_point = BodyPoint{1, {0.1, 0.0, 0.0}};
  return r;
}

/// The heavy base with a small block (0.05 m cube, 0.5 kg) on a controlled slider along +x,
/// centre at (0, 0, 0.3), not touching the ground.
inline RobotInstance slider_block(double lower, double upper, ServoInstance servo) {
  RobotInstance r;
  r.name = "slider_block";
  r.bodies.push_back(box("base", {1.0, 1.0, 0.1}, 20.0, {0.0, 0.0, 0.05}));
  r.bodies.push_back(box("block", {0.05, 0.05, 0.05}, 0.5, {0.0, 0.0, 0.3}));
  r.bodies[1].collides_with_ground = false;
  JointInstance j;
  j.name = "slider";
  j.type = JointType::kPrismatic;
  j.parent = 0;
  j.child = 1;
  j.anchor = {0.0, 0.0, 0.3};
  j.axis = {1.0, 0.0, 0.0};
  j.lower = lower;
  j.upper = upper;
  j.servo = servo;
  r.joints.push_back(j);
  r.controlled.push_back(TargetRange{0, lower, upper});
  return r;
}

/// A hand-built quadruped after the study (docs/study.md#robot): torso 0.30 x 0.15 x 0.01 m (2 kg); per limb an
/// arm (yaw joint, axis z) sticking out sideways, a leg hanging down (joint about x) and a foot
/// on a locked prismatic joint at `extension`; segments 5 x 2.5 x 0.5 cm, 0.25 kg. Standing,
/// the torso centre is 0.100 m + extension above the ground; it starts `drop` higher.
/// Controlled: arm0, leg0, arm1, leg1, arm3, leg3, arm4, leg4 with ranges +-range_scale*90 deg.
inline RobotInstance quadruped(double extension, double range_scale = 1.0, double drop = 0.002) {
  RobotInstance r;
  r.name = "quadruped_fixture";
  const double h = 0.100 + extension + drop;
  r.bodies.push_back(box("torso", {0.30, 0.15, 0.01}, 2.0, {0.0, 0.0, h}));
  const ServoInstance servo{25.0, 2.0, 10.0};
  const double range = range_scale * kPi / 2.0;
  const int limb_ids[4] = {0, 1, 3, 4};
  const double limb_x[4] = {0.125, -0.125, 0.125, -0.125};
  const double limb_side[4] = {1.0, 1.0, -1.0, -1.0};
  for (int k = 0; k < 4; ++k) {
    const std::string id = std::to_string(limb_ids[k]);
    const double x = limb_x[k];
    const double s = limb_side[k];
    const int arm = static_cast<int>(r.bodies.size());
    r.bodies.push_back(box("arm" + id, {0.025, 0.05, 0.005}, 0.25, {x, s * 0.1, h}));
    r.bodies.back().collides_with_ground = false;
    r.bodies.push_back(box("leg" + id, {0.025, 0.005, 0.05}, 0.25, {x, s * 0.125, h - 0.025}));
    r.bodies.push_back(
        box("foot" + id, {0.025, 0.005, 0.05}, 0.25, {x, s * 0.125, h - 0.075 - extension}));
    JointInstance arm_joint;
    arm_joint.name = "arm" + id;
    arm_joint.parent = 0;
    arm_joint.child = arm;
    arm_joint.anchor = {x, s * 0.075, h};
    arm_joint.axis = {0.0, 0.0, 1.0};
    arm_joint.lower = -kPi / 2.0;
    arm_joint.upper = kPi / 2.0;
    arm_joint.servo = servo;
    JointInstance leg_joint = arm_joint;
    leg_joint.name = "leg" + id;
    leg_joint.parent = arm;
    leg_joint.child = arm + 1;
    leg_joint.anchor = {x, s * 0.125, h};
    leg_joint.axis = {1.0, 0.0, 0.0};
    JointInstance foot_joint;
    foot_joint.name = "extension" + id;
    foot_joint.type = JointType::kPrismatic;
    foot_joint.parent = arm + 1;
    foot_joint.child = arm + 2;
    foot_joint.anchor = {x, s * 0.125, h - 0.025};
    foot_joint.axis = {0.0, 0.0, -1.0};
    foot_joint.lower = -extension;
    foot_joint.upper = 0.075 - extension;
    foot_joint.locked = true;
    const int first = static_cast<int>(r.joints.size());
    r.joints.push_back(arm_joint);
    r.joints.push_back(leg_joint);
    r.joints.push_back(foot_joint);
    r.controlled.push_back(TargetRange{first, -range, range});
    r.controlled.push_back(TargetRange{first + 1, -range, range});
  }
  r.tracked_point = BodyPoint{0, {0.15, 0.0, 0.0}};
  return r;
}

}  // namespace morphodev::conformance
