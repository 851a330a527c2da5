#pragma once

/// @file
/// Parameters of the physics.simbody plugin: their JSON Schema (the one statement of names,
/// ranges and defaults), their typed form, and the one list tying each field to its key.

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

/// Schema names of IntegratorKind (nlohmann's enum mapping; the schema's enum lists the same).
NLOHMANN_JSON_SERIALIZE_ENUM(IntegratorKind,
                             {{IntegratorKind::kLinearlyImplicitEuler, "linearly_implicit_euler"},
                              {IntegratorKind::kSemiExplicitEuler, "semi_explicit_euler"},
                              {IntegratorKind::kSemiExplicitEuler2, "semi_explicit_euler2"},
                              {IntegratorKind::kRungeKutta2, "runge_kutta_2"},
                              {IntegratorKind::kRungeKutta3, "runge_kutta_3"},
                              {IntegratorKind::kRungeKuttaMerson, "runge_kutta_merson"},
                              {IntegratorKind::kVerlet, "verlet"},
                              {IntegratorKind::kExplicitEuler, "explicit_euler"}})

/// Schema names of ContactModel.
NLOHMANN_JSON_SERIALIZE_ENUM(ContactModel,
                             {{ContactModel::kHuntCrossley, "hunt_crossley"},
                              {ContactModel::kSmoothSphereHalfSpace, "smooth_sphere_half_space"}})

/// Schema names of ContactSpheres.
NLOHMANN_JSON_SERIALIZE_ENUM(ContactSpheres, {{ContactSpheres::kBottomCorners, "bottom_corners"},
                                              {ContactSpheres::kAllCorners, "all_corners"}})

/// The plugin parameters, typed. No defaults here: they come from the schema (parse_parameters).
struct SimbodyParameters {
  /// Integrator used for every sub-step.
  IntegratorKind integrator{};
  /// Fixed sub-steps per physics step (ignored with error control).
  int substeps{};
  /// Let the integrator choose its steps to meet `accuracy` instead of fixed sub-steps.
  bool error_control{};
  /// Relative accuracy with error control.
  double accuracy{};
  /// Merge bodies joined by locked joints into one Simbody body (else Weld mobilizers).
  bool merge_locked_joints{};
  /// Contact force element.
  ContactModel contact_model{};
  /// Contact sphere placement.
  ContactSpheres contact_spheres{};
  /// Radius of each contact sphere in m.
  double contact_sphere_radius{};
  /// Plane-strain modulus of the contact in N/m^2.
  double stiffness{};
  /// Hunt-Crossley dissipation in s/m.
  double dissipation{};
  /// Coulomb friction coefficient (static and dynamic).
  double friction{};
  /// Viscous friction coefficient in s/m.
  double viscous_friction{};
  /// Slip speed in m/s below which friction is proportional to slip speed.
  double transition_velocity{};
  /// Sharpness (1/m) of the tanh that switches the Hertz force on at zero penetration.
  double hertz_smoothing{};
  /// Sharpness (s/m) of the tanh that cuts the Hunt-Crossley force when it would pull.
  double hunt_crossley_smoothing{};
  /// Regularising constant inside the Hertz force's square root, in m^2.
  double constant_contact_force{};
  /// Stiffness of the joint limit stops in N m/rad (or N/m).
  double limit_stiffness{};
  /// Dissipation of the joint limit stops in s/rad (or s/m).
  double limit_dissipation{};
  /// Servo velocity gain k_v in N m s/rad: torque = clamp(k_v * speed error, +-max_effort).
  double servo_velocity_gain{};
  /// Servo velocity gain of prismatic joints in N s/m (a held leg extension under 10 N sags
  /// 10 / (k_v gain) m: 50 um at gain 20 1/s).
  double servo_velocity_gain_linear{};
};

/// Visits every field with its key: visit("integrator", p.integrator), ... (the one field list).
template <typename P, typename Visitor>
void for_each_field(P& p, Visitor&& visit) {
  visit("integrator", p.integrator);
  visit("substeps", p.substeps);
  visit("error_control", p.error_control);
  visit("accuracy", p.accuracy);
  visit("merge_locked_joints", p.merge_locked_joints);
  visit("contact_model", p.contact_model);
  visit("contact_spheres", p.contact_spheres);
  visit("contact_sphere_radius", p.contact_sphere_radius);
  visit("stiffness", p.stiffness);
  visit("dissipation", p.dissipation);
  visit("friction", p.friction);
  visit("viscous_friction", p.viscous_friction);
  visit("transition_velocity", p.transition_velocity);
  visit("hertz_smoothing", p.hertz_smoothing);
  visit("hunt_crossley_smoothing", p.hunt_crossley_smoothing);
  visit("constant_contact_force", p.constant_contact_force);
  visit("limit_stiffness", p.limit_stiffness);
  visit("limit_dissipation", p.limit_dissipation);
  visit("servo_velocity_gain", p.servo_velocity_gain);
  visit("servo_velocity_gain_linear", p.servo_velocity_gain_linear);
}

/// Reads parameters that the registry validated; a missing key takes the schema's default
/// (parse_parameters({}) gives the defaults). Ranges are the schema's and not checked again.
/// @throws nlohmann::json::exception when a value has another type.
SimbodyParameters parse_parameters(const nlohmann::json& params);

}  // namespace morphodev::simbody
