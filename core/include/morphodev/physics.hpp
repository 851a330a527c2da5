#pragma once

/// @file
/// The physics plugin interface: a backend builds a Simulation from a RobotInstance.

#include <memory>
#include <string>
#include <vector>

#include "morphodev/geometry.hpp"
#include "morphodev/plugin_base.hpp"
#include "morphodev/robot_instance.hpp"

namespace morphodev {

/// State of one body at an instant.
struct BodyState {
  /// Pose of the body's centre of mass in the world frame.
  Pose pose;
  /// Linear velocity of the centre of mass, world frame.
  Vec3 linear_velocity{0.0, 0.0, 0.0};
  /// Angular velocity, world frame.
  Vec3 angular_velocity{0.0, 0.0, 0.0};
};

/// What a Simulation reports after a step.
struct Observation {
  /// Simulated time in seconds since the start.
  double time = 0.0;
  /// One entry per RobotInstance::bodies, same order.
  std::vector<BodyState> bodies;
  /// One entry per RobotInstance::joints, same order, relative to the start pose.
  std::vector<double> joint_positions;
  /// False once the state is numerically broken (NaN, absurd velocity, deep penetration).
  bool sane = true;
};

/// World position of a point fixed on a body.
Vec3 world_point(const Observation& observation, const BodyPoint& point);

/// Settings the core imposes on every backend.
struct PhysicsSettings {
  /// Fixed physics step in seconds.
  double step = 0.005;
  /// Gravity along world z in m/s^2.
  double gravity = -9.81;
};

/// One running simulation of one robot. Not thread-safe; one per evaluation.
class Simulation {
 public:
  virtual ~Simulation() = default;

  /// Sets the servo targets of the controlled joints, in RobotInstance::controlled order.
  /// @pre targets.size() == robot.controlled.size().
  virtual void set_targets(const std::vector<double>& targets) = 0;

  /// Advances one fixed physics step.
  virtual void step() = 0;

  /// The state after the last step (or the start state). Valid until the next step().
  virtual const Observation& observe() = 0;
};

/// A physics engine. create() must be callable from several threads at once.
class PhysicsBackend : public PluginBase {
 public:
  /// Builds a simulation of the robot at its start pose.
  /// @throws std::invalid_argument when the robot cannot be built.
  virtual std::unique_ptr<Simulation> create(const RobotInstance& robot,
                                             const PhysicsSettings& settings) const = 0;
};

/// Plugin kind tag used by the registration macro.
template <>
struct PluginKindOf<PhysicsBackend> {
  /// The kind of every class derived from PhysicsBackend.
  static constexpr PluginKind value = PluginKind::kPhysics;
};

inline Vec3 world_point(const Observation& observation, const BodyPoint& point) {
  const BodyState& state = observation.bodies.at(static_cast<size_t>(point.body));
  const Quaternion& q = state.pose.orientation;
  const Vec3& v = point.offset;
  // v' = v + 2w (u x v) + 2 u x (u x v), u = (x, y, z).
  const Vec3 u{q[1], q[2], q[3]};
  const Vec3 t{2.0 * (u[1] * v[2] - u[2] * v[1]), 2.0 * (u[2] * v[0] - u[0] * v[2]),
               2.0 * (u[0] * v[1] - u[1] * v[0])};
  const Vec3 ut{u[1] * t[2] - u[2] * t[1], u[2] * t[0] - u[0] * t[2], u[0] * t[1] - u[1] * t[0]};
  const Vec3& p = state.pose.position;
  return {p[0] + v[0] + q[0] * t[0] + ut[0], p[1] + v[1] + q[0] * t[1] + ut[1],
          p[2] + v[2] + q[0] * t[2] + ut[2]};
}

}  // namespace morphodev
