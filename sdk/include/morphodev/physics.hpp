#pragma once

/// @file
/// The physics plugin interface: a backend builds a Simulation from a RobotInstance.

#include <cmath>
#include <cstddef>
#include <memory>
#include <stdexcept>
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
  /// False once the state is broken (BlowUpRule); it stays false.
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

/// The blow-up rule every backend obeys, applied by Simulation after every step: the state is
/// broken (sane = false for good) when a target is not finite, the engine reports a failure,
/// any observed number is not finite, a body moves faster than kMaxLinearSpeed or spins faster
/// than kMaxAngularSpeed, or the lowest corner of a ground-colliding box is more than
/// kMaxPenetration below the ground (z = 0).
struct BlowUpRule {
  /// Largest plausible linear speed of a body, m/s.
  static constexpr double kMaxLinearSpeed = 50.0;
  /// Largest plausible angular speed of a body, rad/s.
  static constexpr double kMaxAngularSpeed = 500.0;
  /// Deepest plausible penetration of the ground by a box corner, m.
  static constexpr double kMaxPenetration = 0.05;
};

/// One running simulation of one robot. Not thread-safe; one per evaluation.
///
/// The public methods state the contract once for every backend (non-virtual interface):
/// they check the target count, apply the blow-up rule and keep the time; a backend implements
/// only the protected do_* methods.
class Simulation {
 public:
  virtual ~Simulation() = default;

  /// Sets the servo targets of the controlled joints, in RobotInstance::controlled order.
  /// A non-finite target breaks the simulation (observe().sane becomes false).
  /// @throws std::invalid_argument when targets.size() != robot.controlled.size().
  void set_targets(const std::vector<double>& targets) {
    if (targets.size() != controlled_) {
      throw std::invalid_argument("physics: " + std::to_string(targets.size()) +
                                  " targets given, " + std::to_string(controlled_) +
                                  " controlled joints");
    }
    for (double t : targets) {
      if (!std::isfinite(t)) observation_.sane = false;
    }
    if (observation_.sane) do_set_targets(targets);
  }

  /// Advances one fixed physics step and applies the blow-up rule. Once the state is broken,
  /// only the time advances.
  void step() {
    ++steps_;
    observation_.time = static_cast<double>(steps_) * step_;
    if (!observation_.sane) return;
    const bool engine_ok = do_step();
    do_observe(observation_);
    observation_.sane = engine_ok && plausible();
  }

  /// The state after the last step (or the start state). Valid until the next step().
  const Observation& observe() const { return observation_; }

 protected:
  /// Records what the blow-up rule needs. The derived constructor ends with start().
  Simulation(const RobotInstance& robot, const PhysicsSettings& settings)
      : controlled_(robot.controlled.size()), step_(settings.step) {
    for (const BodyInstance& body : robot.bodies) {
      half_sizes_.push_back({0.5 * body.size[0], 0.5 * body.size[1], 0.5 * body.size[2]});
      on_ground_.push_back(body.collides_with_ground);
    }
    observation_.bodies.resize(robot.bodies.size());
    observation_.joint_positions.resize(robot.joints.size());
  }

  /// Observes the start state; the derived constructor calls it last.
  void start() {
    do_observe(observation_);
    observation_.sane = plausible();
  }

  /// Stores finite targets, one per controlled joint (count checked).
  virtual void do_set_targets(const std::vector<double>& targets) = 0;
  /// Advances one step; returns false when the engine failed (an exception, a reset).
  virtual bool do_step() = 0;
  /// Fills observation.bodies and observation.joint_positions (already sized) with the state.
  virtual void do_observe(Observation& observation) = 0;

 private:
  bool plausible() const {
    const double v2 = BlowUpRule::kMaxLinearSpeed * BlowUpRule::kMaxLinearSpeed;
    const double w2 = BlowUpRule::kMaxAngularSpeed * BlowUpRule::kMaxAngularSpeed;
    for (double q : observation_.joint_positions) {
      if (!std::isfinite(q)) return false;
    }
    for (size_t b = 0; b < observation_.bodies.size(); ++b) {
      const BodyState& s = observation_.bodies[b];
      const Vec3& p = s.pose.position;
      const Quaternion& q = s.pose.orientation;
      const Vec3& v = s.linear_velocity;
      const Vec3& w = s.angular_velocity;
      // Written so that NaN fails every comparison.
      if (!(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] <= v2 &&
            w[0] * w[0] + w[1] * w[1] + w[2] * w[2] <= w2 && std::isfinite(p[0] + p[1] + p[2]) &&
            std::isfinite(q[0] + q[1] + q[2] + q[3]))) {
        return false;
      }
      if (!on_ground_[b]) continue;
      // Lowest corner: the centre minus the half extents projected on world z (row 3 of R).
      const Vec3 rz{2.0 * (q[1] * q[3] - q[0] * q[2]), 2.0 * (q[2] * q[3] + q[0] * q[1]),
                    1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2])};
      const Vec3& e = half_sizes_[b];
      const double lowest =
          p[2] - std::abs(rz[0]) * e[0] - std::abs(rz[1]) * e[1] - std::abs(rz[2]) * e[2];
      if (!(lowest >= -BlowUpRule::kMaxPenetration)) return false;
    }
    return true;
  }

  size_t controlled_;
  double step_;
  std::vector<Vec3> half_sizes_;
  std::vector<bool> on_ground_;
  long long steps_ = 0;
  Observation observation_;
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
