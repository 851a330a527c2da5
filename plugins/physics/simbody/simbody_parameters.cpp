#include "simbody_parameters.hpp"

#include "morphodev/plugin_parameters.hpp"

namespace morphodev::simbody {

const char* const kParametersSchema = R"schema({
  "$schema": "http://json-schema.org/draft-07/schema#",
  "title": "physics.simbody parameters",
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "integrator": {
      "description": "Simbody integrator for each sub-step",
      "enum": ["linearly_implicit_euler", "semi_explicit_euler", "semi_explicit_euler2", "runge_kutta_2", "runge_kutta_3",
               "runge_kutta_merson", "verlet", "explicit_euler"],
      "default": "linearly_implicit_euler"
    },
    "substeps": {
      "description": "fixed integrator steps per physics step (ignored with error_control)",
      "type": "integer", "minimum": 1, "maximum": 1000, "default": 1
    },
    "error_control": {
      "description": "let the integrator pick its step sizes to meet accuracy",
      "type": "boolean", "default": false
    },
    "accuracy": {
      "description": "relative accuracy with error_control",
      "type": "number", "exclusiveMinimum": 0, "maximum": 1, "default": 0.001
    },
    "merge_locked_joints": {
      "description": "bodies on locked joints become part of their parent body (else Weld mobilizers)",
      "type": "boolean", "default": true
    },
    "contact_model": {
      "description": "hunt_crossley: one element for all spheres; smooth_sphere_half_space: Simbody's element per sphere",
      "enum": ["hunt_crossley", "smooth_sphere_half_space"], "default": "hunt_crossley"
    },
    "contact_spheres": {
      "description": "contact spheres at the 4 lowest or at all 8 corners of each colliding box",
      "enum": ["bottom_corners", "all_corners"], "default": "bottom_corners"
    },
    "contact_sphere_radius": {
      "description": "radius of each corner sphere in m",
      "type": "number", "exclusiveMinimum": 0, "maximum": 0.05, "default": 0.002
    },
    "stiffness": {
      "description": "plane-strain modulus of the Hertz contact in N/m^2",
      "type": "number", "exclusiveMinimum": 0, "default": 1e8
    },
    "dissipation": {
      "description": "Hunt-Crossley dissipation in s/m",
      "type": "number", "minimum": 0, "default": 1.0
    },
    "friction": {
      "description": "Coulomb friction coefficient mu (static and dynamic)",
      "type": "number", "minimum": 0, "default": 1.0
    },
    "viscous_friction": {
      "description": "viscous friction coefficient in s/m",
      "type": "number", "minimum": 0, "default": 0.0
    },
    "transition_velocity": {
      "description": "slip speed in m/s below which friction grows linearly with slip",
      "type": "number", "exclusiveMinimum": 0, "default": 0.001
    },
    "hertz_smoothing": {
      "description": "sharpness in 1/m of the tanh switching the Hertz force on at contact",
      "type": "number", "exclusiveMinimum": 0, "default": 1e5
    },
    "hunt_crossley_smoothing": {
      "description": "sharpness in s/m of the tanh removing pulling Hunt-Crossley forces",
      "type": "number", "exclusiveMinimum": 0, "default": 50.0
    },
    "constant_contact_force": {
      "description": "regularising constant in m^2 inside the Hertz force",
      "type": "number", "exclusiveMinimum": 0, "default": 1e-12
    },
    "limit_stiffness": {
      "description": "stiffness of the joint limit stops in N m/rad (N/m for sliders)",
      "type": "number", "exclusiveMinimum": 0, "default": 100000.0
    },
    "limit_dissipation": {
      "description": "dissipation of the joint limit stops in s/rad (s/m for sliders)",
      "type": "number", "minimum": 0, "default": 1.0
    },
    "servo_velocity_gain": {
      "description": "k_v in N m s/rad: servo torque = clamp(k_v (target speed - speed), +-max_effort)",
      "type": "number", "exclusiveMinimum": 0, "default": 10.0
    },
    "servo_velocity_gain_linear": {
      "description": "k_v of prismatic joints' servos in N s/m: force = clamp(k_v (target speed - speed), +-max_effort)",
      "type": "number", "exclusiveMinimum": 0, "default": 10000.0
    }
  }
})schema";

SimbodyParameters parse_parameters(const nlohmann::json& params) {
  static const nlohmann::json schema = nlohmann::json::parse(kParametersSchema);
  SimbodyParameters p;
  read_fields(with_schema_defaults(schema, params), p);
  return p;
}

}  // namespace morphodev::simbody
