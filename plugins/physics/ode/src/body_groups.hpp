#pragma once

/// @file
/// Which robot bodies become one ODE body: bodies joined by locked joints are merged into a
/// rigid group placed at the group's centre of mass, with the orientation of its first body.

#include <vector>

#include "morphodev/geometry.hpp"
#include "morphodev/robot_instance.hpp"
#include "morphodev/rotation.hpp"

namespace morphodev::ode {

/// Where one robot body sits inside its group's ODE body.
struct GroupMember {
  /// Index of the group (and ODE body).
  int group = 0;
  /// Position of the body's centre in the group frame.
  Vec3 offset{0.0, 0.0, 0.0};
  /// Orientation of the body relative to the group frame.
  Quaternion rotation = kIdentityRotation;
  /// Whether offset is zero and rotation the identity (the body is its group's frame).
  bool is_frame = true;
};

/// A rigid group of robot bodies, simulated as one ODE body.
struct BodyGroup {
  /// Robot body indices, ascending; the first gives the orientation.
  std::vector<int> bodies;
  /// Start pose of the group frame (centre of mass, first body's orientation), world frame.
  Pose pose;
  /// Total mass in kg.
  double mass = 0.0;
  /// Mass-weighted start velocity of the members, world frame.
  Vec3 initial_velocity{0.0, 0.0, 0.0};
};

/// The grouping of a robot's bodies.
struct BodyGroups {
  /// Groups in order of their first body; group 0 holds body 0.
  std::vector<BodyGroup> groups;
  /// One entry per robot body.
  std::vector<GroupMember> members;
  /// One entry per robot joint: true when the joint lies inside a group (locked and merged).
  std::vector<bool> merged_joint;
};

/// Groups the bodies. With merge false every body is its own group.
BodyGroups group_bodies(const RobotInstance& robot, bool merge);

}  // namespace morphodev::ode
