#pragma once

/// @file
/// Parameters of the physics.mujoco plugin: the JSON Schema (the one statement of names, ranges
/// and defaults), the typed fields, and the one list tying each field to its key.

#include <string>

#include <nlohmann/json.hpp>

namespace morphodev::mujoco {

/// JSON Schema (draft 7) of the plugin parameters; every property has a default.
extern const char* const kParametersSchema;

/// The plugin parameters, typed. No defaults here: they come from the schema.
struct MujocoParameters {
  /// Coulomb friction coefficient robot/ground.
  double friction;
  /// Servo velocity gain k_v of revolute joints, N m s/rad.
  double servo_velocity_gain;
  /// Servo velocity gain k_v of prismatic joints, N s/m.
  double servo_velocity_gain_linear;
  /// Time constant of contact softness (MuJoCo solref), s.
  double contact_timeconst;
  /// Damping ratio of contact softness (MuJoCo solref).
  double contact_dampratio;
  /// Time constant of joint-limit softness (MuJoCo solreflimit), s.
  double limit_timeconst;
  /// Friction cone: "pyramidal" or "elliptic".
  std::string cone;
  /// Most iterations of MuJoCo's Newton constraint solver per step.
  int solver_iterations;
  /// Iterations of MuJoCo's no-slip post-solver (0: off).
  int noslip_iterations;
};

/// Visits every field with its key: visit("friction", p.friction), ... (the one field list).
template <typename P, typename Visitor>
void for_each_field(P& p, Visitor&& visit) {
  visit("friction", p.friction);
  visit("servo_velocity_gain", p.servo_velocity_gain);
  visit("servo_velocity_gain_linear", p.servo_velocity_gain_linear);
  visit("contact_timeconst", p.contact_timeconst);
  visit("contact_dampratio", p.contact_dampratio);
  visit("limit_timeconst", p.limit_timeconst);
  visit("cone", p.cone);
  visit("solver_iterations", p.solver_iterations);
  visit("noslip_iterations", p.noslip_iterations);
}

/// Reads parameters that the registry validated and completed.
/// @throws nlohmann::json::exception when a key is missing or has the wrong type.
MujocoParameters read_parameters(const nlohmann::json& resolved);

}  // namespace morphodev::mujoco
