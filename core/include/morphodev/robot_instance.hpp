#pragma once

/// @file
/// A concrete robot: numbers only, every morphology parameter already applied. This is what
/// physics backends build; they never see the robot file or the morphology parameters.

#include <string>
#include <vector>

#include "morphodev/geometry.hpp"

namespace morphodev {

/// A rigid body, a box with uniform density.
struct BodyInstance {
  /// Unique name from the robot file.
  std::string name;
  /// Full box extents along the body's own x, y, z axes.
  Vec3 size{0.0, 0.0, 0.0};
  /// Mass in kg.
  double mass = 0.0;
  /// Start pose in the world frame.
  Pose pose;
  /// Linear velocity at the start, world frame (zero for robots; used by physics tests).
  Vec3 initial_velocity{0.0, 0.0, 0.0};
  /// Whether the body collides with the ground.
  bool collides_with_ground = true;
};

/// Kind of a joint.
enum class JointType { kRevolute, kPrismatic };

/// A position-controlled servo: target velocity = clamp(gain * (target - position), +-max_speed),
/// reached with at most max_effort of torque (revolute) or force (prismatic).
struct ServoInstance {
  /// Proportional gain in 1/s.
  double gain = 0.0;
  /// Maximum torque in N m (revolute) or force in N (prismatic).
  double max_effort = 0.0;
  /// Maximum joint speed in rad/s or m/s.
  double max_speed = 0.0;
};

/// A joint between two bodies of the robot.
struct JointInstance {
  /// Unique name from the robot file.
  std::string name;
  /// Revolute (hinge) or prismatic (slider).
  JointType type = JointType::kRevolute;
  /// Index of the parent body in RobotInstance::bodies.
  int parent = -1;
  /// Index of the child body in RobotInstance::bodies.
  int child = -1;
  /// Joint anchor in world coordinates at the start pose.
  Vec3 anchor{0.0, 0.0, 0.0};
  /// Unit joint axis in world coordinates at the start pose.
  Vec3 axis{0.0, 0.0, 1.0};
  /// Lower position limit (rad or m), relative to the start pose.
  double lower = 0.0;
  /// Upper position limit (rad or m), relative to the start pose.
  double upper = 0.0;
  /// A locked joint holds its start pose rigidly and takes no target.
  bool locked = false;
  /// Servo driving the joint; ignored when locked.
  ServoInstance servo;
};

/// A point fixed on a body, for example the head that the fitness tracks.
struct BodyPoint {
  /// Index of the body in RobotInstance::bodies.
  int body = 0;
  /// Offset from the body's centre in the body frame.
  Vec3 offset{0.0, 0.0, 0.0};
};

/// The target range of one controlled joint, after the morphology has scaled it.
struct TargetRange {
  /// Joint index in RobotInstance::joints.
  int joint = -1;
  /// Lowest target (rad or m).
  double lower = 0.0;
  /// Highest target (rad or m).
  double upper = 0.0;
};

/// A concrete robot ready to be built by a physics backend.
struct RobotInstance {
  /// Robot name from the file.
  std::string name;
  /// Bodies; index 0 is the root (free-floating) body.
  std::vector<BodyInstance> bodies;
  /// Joints; the joints form a tree rooted at body 0.
  std::vector<JointInstance> joints;
  /// The joints the controller drives, in controller output order, with their target ranges.
  std::vector<TargetRange> controlled;
  /// The point the fitness function tracks.
  BodyPoint tracked_point;
};

}  // namespace morphodev
