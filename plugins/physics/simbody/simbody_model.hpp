#pragma once

/// @file
/// Translation of a RobotInstance into a Simbody MultibodySystem.

#include <memory>
#include <vector>

#include <Simbody.h>

#include "contact_force.hpp"
#include "morphodev/physics.hpp"
#include "morphodev/robot_instance.hpp"
#include "servo_force.hpp"
#include "simbody_parameters.hpp"

namespace morphodev::simbody {

/// How a RobotInstance joint became a Simbody mobilizer.
enum class MobilizerKind { kPin, kSlider, kWeld };

/// One RobotInstance joint in the Simbody model.
struct ModelJoint {
  /// Mobilizer kind (locked joints are welds).
  MobilizerKind kind = MobilizerKind::kWeld;
  /// The child body, whose mobilizer is this joint.
  SimTK::MobilizedBody child;
  /// Index of this joint's servo channel, or -1 when it has none (welded or zero gain).
  int servo = -1;
  /// Lower limit relative to the start pose.
  double lower = 0.0;
  /// Upper limit relative to the start pose.
  double upper = 0.0;
};

/// A robot built in Simbody: one system per simulation, nothing shared between them.
/// Not movable: the subsystem handles refer to the system.
struct SimbodyModel {
  /// The whole system.
  SimTK::MultibodySystem system;
  /// Bodies and mobilizers.
  SimTK::SimbodyMatterSubsystem matter{system};
  /// Gravity, contacts, limits and servos.
  SimTK::GeneralForceSubsystem forces{system};
  /// One entry per RobotInstance body, same order: the Simbody body carrying it (its own, or
  /// the body it was merged into across locked joints).
  std::vector<SimTK::MobilizedBody> bodies;
  /// Pose of each RobotInstance body in the frame of its Simbody body (identity unless merged).
  std::vector<SimTK::Transform> offsets;
  /// One entry per RobotInstance joint, same order.
  std::vector<ModelJoint> joints;
  /// The servos; owned by `forces`.
  ServoForce* servos = nullptr;
  /// Number of contact spheres created.
  int contact_spheres = 0;
  /// The corner-sphere contact model; owned by `forces` when it computes the contact forces,
  /// by `contact_owner` when Simbody's SmoothSphereHalfSpaceForce elements do.
  ContactForce* contact_model = nullptr;
  /// Owner of contact_model when it only serves the implicit integrator's linearisation.
  std::unique_ptr<ContactForce> contact_owner;
  /// Servo velocity gain k_v.
  double servo_velocity_gain = 0.0;
  /// Joint limit stop stiffness.
  double limit_stiffness = 0.0;
  /// Joint limit stop dissipation.
  double limit_dissipation = 0.0;

  SimbodyModel() = default;
  SimbodyModel(const SimbodyModel&) = delete;
  SimbodyModel& operator=(const SimbodyModel&) = delete;
};

/// Builds the system (topology realised) for a robot.
/// @throws std::invalid_argument when the joints do not form a tree rooted at body 0, a joint
/// names a missing body, or a body or joint is degenerate.
std::unique_ptr<SimbodyModel> build_model(const RobotInstance& robot,
                                          const PhysicsSettings& settings,
                                          const SimbodyParameters& params);

/// Puts a state of the built model (for example its default state) at the robot's start pose
/// and velocity, realised to Velocity.
void set_start_state(const SimbodyModel& model, const RobotInstance& robot, SimTK::State& state);

}  // namespace morphodev::simbody
