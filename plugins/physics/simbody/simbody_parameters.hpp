#pragma once

/// @file
/// Parameters of the physics.simbody plugin: their JSON Schema and their typed form.

#include <string>

#include <nlohmann/json.hpp>

namespace morphodev::simbody {

/// JSON Schema (draft 7) of the plugin parameters; every property has a default.
extern const char* const kParametersSchema;

/// Which Simbody integrator advances the system.
enum class IntegratorKind {
  kLinearlyImplicitEuler,
  kSemiExplicitEuler,
  kSemiExplicitEuler2,
  kRungeKutta2,
  kRungeKutta3,
  kRungeKuttaMerson,
  kVerlet,
  kExplicitEuler
};

/// Which force element computes the sphere-ground contacts.
enum class ContactModel { kHuntCrossley, kSmoothSphereHalfSpace };

/// Where contact spheres sit on each ground-colliding box.
enum class ContactSpheres { kBottomCorners, kAllCorners };

/// The plugin parameters, typed.
struct SimbodyParameters {
  /// Integrator used for every sub-step.
  IntegratorKind integrator = IntegratorKind::kLinearlyImplicitEuler;
  /// Fixed sub-steps per physics step (ignored with error control).
  int substeps = 1;
  /// Let the integrator choose its steps to meet `accuracy` instead of fixed sub-steps.
  bool error_control = false;
  /// Relative accuracy with error control.
  double accuracy = 1e-3;
  /// Merge bodies joined by locked joints into one Simbody body (else Weld mobilizers).
  bool merge_locked_joints = true;
  /// Contact force element.
  ContactModel contact_model = ContactModel::kHuntCrossley;
  /// Contact sphere placement.
  ContactSpheres contact_spheres = ContactSpheres::kBottomCorners;
  /// Radius of each contact sphere in m.
  double contact_sphere_radius = 0.002;
  /// Plane-strain modulus of the contact in N/m^2.
  double stiffness = 1e8;
  /// Hunt-Crossley dissipation in s/m.
  double dissipation = 1.0;
  /// Coulomb friction coefficient (static and dynamic).
  double friction = 1.0;
  /// Viscous friction coefficient in s/m.
  double viscous_friction = 0.0;
  /// Slip speed in m/s below which friction is proportional to slip speed.
  double transition_velocity = 0.001;
  /// Sharpness (1/m) of the tanh that switches the Hertz force on at zero penetration.
  double hertz_smoothing = 1e5;
  /// Sharpness (s/m) of the tanh that cuts the Hunt-Crossley force when it would pull.
  double hunt_crossley_smoothing = 50.0;
  /// Regularising constant inside the Hertz force's square root, in m^2.
  double constant_contact_force = 1e-12;
  /// Stiffness of the joint limit stops in N m/rad (or N/m).
  double limit_stiffness = 1e5;
  /// Dissipation of the joint limit stops in s/rad (or s/m).
  double limit_dissipation = 1.0;
  /// Servo velocity gain k_v in N m s/rad: torque = clamp(k_v * speed error, +-max_effort).
  double servo_velocity_gain = 10.0;
  /// Servo velocity gain of prismatic joints in N s/m (a held leg extension under 10 N sags
  /// 10 / (k_v gain) m: 50 um at gain 20 1/s).
  double servo_velocity_gain_linear = 1e4;
};

/// Reads validated parameters (defaults already filled in); missing keys keep the defaults.
/// @throws std::invalid_argument when a value is out of range.
SimbodyParameters parse_parameters(const nlohmann::json& params);

}  // namespace morphodev::simbody
