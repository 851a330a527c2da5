#pragma once

/// @file
/// A concrete robot: numbers only, every morphology parameter already applied. This is what
/// physics backends build; they never see the robot file or the morphology parameters.

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "morphodev/geometry.hpp"

namespace morphodev {

/// Shape of a body's collision geometry (and of its default inertia).
enum class BodyShape {
  /// A box of full extents size.
  kBox,
  /// A cylinder along the body's z axis: diameter size[0] (== size[1]), length size[2].
  kCylinder,
};

/// An inertia tensor about the centre of mass in the body frame, kg m^2:
/// {Ixx, Iyy, Izz, Ixy, Ixz, Iyz} (products of inertia as the tensor's off-diagonal entries).
using InertiaTensor = std::array<double, 6>;

/// A rigid body.
struct BodyInstance {
  /// Unique name from the robot file.
  std::string name;
  /// Shape of the body.
  BodyShape shape = BodyShape::kBox;
  /// Full extents along the body's own x, y, z axes (a cylinder: diameter, diameter, length).
  Vec3 size{0.0, 0.0, 0.0};
  /// Mass in kg.
  double mass = 0.0;
  /// Inertia about the centre of mass in the body frame; empty: the shape's, uniform density
  /// (use body_inertia()).
  std::optional<InertiaTensor> inertia;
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
  /// Lower position limit (rad or m), relative to the start pose; -infinity when cyclic.
  double lower = 0.0;
  /// Upper position limit (rad or m), relative to the start pose; +infinity when cyclic.
  double upper = 0.0;
  /// A cyclic revolute joint has no position limits: it turns freely past +-pi, its position
  /// is reported continuously (not wrapped), and its servo takes the shorter way to the target
  /// (the error target - position wrapped into [-pi, pi)).
  bool cyclic = false;
  /// A locked joint holds its start pose rigidly and takes no target.
  bool locked = false;
  /// A held joint keeps a degree of freedom; its servo holds it at its start pose (target 0)
  /// within the servo's effort limit, so it yields under a larger load. Not controlled.
  bool held = false;
  /// Servo driving the joint (controlled or held); ignored when locked.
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
  /// Whether bodies of the robot collide with each other (not only with the ground).
  bool self_collision = false;
  /// Body pairs (first < second) that never collide with each other when self_collision is on:
  /// every pair joined directly by a joint, plus the pairs the robot file excludes.
  std::vector<std::pair<int, int>> collision_exclusions;
};

/// The inertia of a body: its own, or that of its shape with uniform density.
inline InertiaTensor body_inertia(const BodyInstance& body) {
  if (body.inertia) return *body.inertia;
  const double m = body.mass;
  const double x = body.size[0], y = body.size[1], z = body.size[2];
  if (body.shape == BodyShape::kCylinder) {
    const double r = x / 2.0;
    const double side = m * (3.0 * r * r + z * z) / 12.0;
    return {side, side, m * r * r / 2.0, 0.0, 0.0, 0.0};
  }
  return {m * (y * y + z * z) / 12.0, m * (x * x + z * z) / 12.0, m * (x * x + y * y) / 12.0,
          0.0, 0.0, 0.0};
}

/// Whether two bodies may collide with each other (self_collision on and the pair not
/// excluded).
inline bool bodies_collide(const RobotInstance& robot, int a, int b) {
  if (!robot.self_collision || a == b) return false;
  const std::pair<int, int> key = a < b ? std::make_pair(a, b) : std::make_pair(b, a);
  for (const auto& pair : robot.collision_exclusions) {
    if (pair == key) return false;
  }
  return true;
}

}  // namespace morphodev
