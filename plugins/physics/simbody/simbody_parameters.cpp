#include "simbody_parameters.hpp"

#include <map>

#include "morphodev/errors.hpp"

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

namespace {

[[noreturn]] void bad(const std::string& key, const std::string& expected) {
  throw InputError("", "/" + key, expected);
}

double positive(const nlohmann::json& params, const std::string& key, double fallback,
                bool zero_allowed) {
  if (!params.contains(key)) return fallback;
  const nlohmann::json& value = params.at(key);
  if (!value.is_number()) bad(key, "a number");
  const double x = value.get<double>();
  if (!(zero_allowed ? x >= 0.0 : x > 0.0)) {
    bad(key, zero_allowed ? "a number >= 0" : "a number > 0");
  }
  return x;
}

template <typename Enum>
Enum choice(const nlohmann::json& params, const std::string& key, Enum fallback,
            const std::map<std::string, Enum>& names) {
  if (!params.contains(key)) return fallback;
  const nlohmann::json& value = params.at(key);
  std::string valid;
  for (const auto& entry : names) valid += (valid.empty() ? "" : ", ") + entry.first;
  if (!value.is_string()) bad(key, "one of " + valid);
  const auto found = names.find(value.get<std::string>());
  if (found == names.end()) bad(key, "one of " + valid);
  return found->second;
}

}  // namespace

SimbodyParameters parse_parameters(const nlohmann::json& params) {
  if (!params.is_object()) throw InputError("", "", "an object of physics.simbody parameters");
  const SimbodyParameters d;
  static const char* const known[] = {"integrator",
                                      "substeps",
                                      "error_control",
                                      "accuracy",
                                      "merge_locked_joints",
                                      "contact_model",
                                      "contact_spheres",
                                      "contact_sphere_radius",
                                      "stiffness",
                                      "dissipation",
                                      "friction",
                                      "viscous_friction",
                                      "transition_velocity",
                                      "hertz_smoothing",
                                      "hunt_crossley_smoothing",
                                      "constant_contact_force",
                                      "limit_stiffness",
                                      "limit_dissipation",
                                      "servo_velocity_gain",
                                      "servo_velocity_gain_linear"};
  for (const auto& item : params.items()) {
    bool found = false;
    for (const char* name : known) found = found || item.key() == name;
    if (!found) bad(item.key(), "no such parameter of physics.simbody");
  }
  SimbodyParameters p;
  p.integrator =
      choice<IntegratorKind>(params, "integrator", d.integrator,
                             {{"linearly_implicit_euler", IntegratorKind::kLinearlyImplicitEuler},
                              {"semi_explicit_euler", IntegratorKind::kSemiExplicitEuler},
                              {"semi_explicit_euler2", IntegratorKind::kSemiExplicitEuler2},
                              {"runge_kutta_2", IntegratorKind::kRungeKutta2},
                              {"runge_kutta_3", IntegratorKind::kRungeKutta3},
                              {"runge_kutta_merson", IntegratorKind::kRungeKuttaMerson},
                              {"verlet", IntegratorKind::kVerlet},
                              {"explicit_euler", IntegratorKind::kExplicitEuler}});
  if (params.contains("substeps")) {
    const nlohmann::json& value = params.at("substeps");
    if (!value.is_number_integer() || value.get<long long>() < 1 || value.get<long long>() > 1000) {
      bad("substeps", "an integer from 1 to 1000");
    }
    p.substeps = value.get<int>();
  }
  if (params.contains("error_control")) {
    if (!params.at("error_control").is_boolean()) bad("error_control", "true or false");
    p.error_control = params.at("error_control").get<bool>();
  }
  p.accuracy = positive(params, "accuracy", d.accuracy, false);
  if (p.accuracy > 1.0) bad("accuracy", "a number in (0, 1]");
  p.contact_model =
      choice<ContactModel>(params, "contact_model", d.contact_model,
                           {{"hunt_crossley", ContactModel::kHuntCrossley},
                            {"smooth_sphere_half_space", ContactModel::kSmoothSphereHalfSpace}});
  p.contact_spheres = choice<ContactSpheres>(params, "contact_spheres", d.contact_spheres,
                                             {{"bottom_corners", ContactSpheres::kBottomCorners},
                                              {"all_corners", ContactSpheres::kAllCorners}});
  p.contact_sphere_radius =
      positive(params, "contact_sphere_radius", d.contact_sphere_radius, false);
  if (p.contact_sphere_radius > 0.05) bad("contact_sphere_radius", "a radius in (0, 0.05] m");
  p.stiffness = positive(params, "stiffness", d.stiffness, false);
  p.dissipation = positive(params, "dissipation", d.dissipation, true);
  p.friction = positive(params, "friction", d.friction, true);
  p.viscous_friction = positive(params, "viscous_friction", d.viscous_friction, true);
  p.transition_velocity = positive(params, "transition_velocity", d.transition_velocity, false);
  p.hertz_smoothing = positive(params, "hertz_smoothing", d.hertz_smoothing, false);
  p.hunt_crossley_smoothing =
      positive(params, "hunt_crossley_smoothing", d.hunt_crossley_smoothing, false);
  p.constant_contact_force =
      positive(params, "constant_contact_force", d.constant_contact_force, false);
  p.limit_stiffness = positive(params, "limit_stiffness", d.limit_stiffness, false);
  p.limit_dissipation = positive(params, "limit_dissipation", d.limit_dissipation, true);
  p.servo_velocity_gain = positive(params, "servo_velocity_gain", d.servo_velocity_gain, false);
  p.servo_velocity_gain_linear =
      positive(params, "servo_velocity_gain_linear", d.servo_velocity_gain_linear, false);
  return p;
}

}  // namespace morphodev::simbody
