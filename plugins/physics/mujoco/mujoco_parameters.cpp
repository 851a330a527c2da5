#include "mujoco_parameters.hpp"

#include "morphodev/plugin_parameters.hpp"

namespace morphodev::mujoco {

const char* const kParametersSchema = R"json({
  "$schema": "http://json-schema.org/draft-07/schema#",
  "title": "physics.mujoco parameters",
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "friction": {"type": "number", "minimum": 0, "default": 1.0,
      "description": "Coulomb friction coefficient robot/ground"},
    "servo_velocity_gain": {"type": "number", "exclusiveMinimum": 0, "default": 10.0,
      "description": "k_v in N m s/rad of the revolute joints' velocity servo: force = clamp(k (target speed - speed) + load, +-max_effort), k = k_v I / (I + h k_v) for joint inertia I and step h"},
    "servo_velocity_gain_linear": {"type": "number", "exclusiveMinimum": 0, "default": 1e4,
      "description": "k_v in N s/m of the prismatic joints' velocity servo; a held joint carrying F sags F / (k_v gain)"},
    "contact_timeconst": {"type": "number", "minimum": 0.002, "maximum": 1, "default": 0.02,
      "description": "contact softness time constant in s (MuJoCo solref[0]); at least twice the physics step"},
    "contact_dampratio": {"type": "number", "exclusiveMinimum": 0, "maximum": 10, "default": 1.0,
      "description": "contact damping ratio (MuJoCo solref[1])"},
    "limit_timeconst": {"type": "number", "minimum": 0.002, "maximum": 1, "default": 0.01,
      "description": "joint-limit softness time constant in s (MuJoCo solreflimit[0])"},
    "cone": {"type": "string", "enum": ["pyramidal", "elliptic"], "default": "pyramidal",
      "description": "friction cone"},
    "solver_iterations": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 100,
      "description": "most Newton solver iterations per step (it stops earlier at tolerance 1e-8)"},
    "noslip_iterations": {"type": "integer", "minimum": 0, "maximum": 100, "default": 0,
      "description": "iterations of the no-slip post-solver that removes contact creep (0: off)"}
  }
})json";

MujocoParameters read_parameters(const nlohmann::json& resolved) {
  MujocoParameters p;
  read_fields(resolved, p);
  return p;
}

}  // namespace morphodev::mujoco
