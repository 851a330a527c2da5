#include "ode_parameters.hpp"

#include <string>

#include "morphodev/plugin_parameters.hpp"

namespace morphodev::ode {

const char* const kParametersSchema = R"json({
  "$schema": "http://json-schema.org/draft-07/schema#",
  "title": "physics.ode parameters",
  "type": "object",
  "additionalProperties": false,
  "properties": {
    "solver": {"type": "string", "enum": ["quickstep", "direct"], "default": "quickstep",
      "description": "quickstep: iterative dWorldQuickStep; direct: exact, slower dWorldStep"},
    "solver_iterations": {"type": "integer", "minimum": 1, "maximum": 1000, "default": 20,
      "description": "dWorldQuickStep iterations per physics step"},
    "sor": {"type": "number", "exclusiveMinimum": 0, "maximum": 2, "default": 1.3,
      "description": "QuickStep successive over-relaxation factor"},
    "erp": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.2,
      "description": "joint error reduction parameter"},
    "cfm": {"type": "number", "minimum": 0, "maximum": 1, "default": 1e-5,
      "description": "joint constraint force mixing"},
    "friction": {"type": "number", "minimum": 0, "default": 1.0,
      "description": "Coulomb friction coefficient robot/ground"},
    "max_contacts": {"type": "integer", "minimum": 1, "maximum": 64, "default": 4,
      "description": "most contact points per geom pair"},
    "contact_erp": {"type": "number", "minimum": 0, "maximum": 1, "default": 0.2,
      "description": "contact error reduction parameter"},
    "contact_cfm": {"type": "number", "minimum": 0, "maximum": 1, "default": 1e-3,
      "description": "contact constraint force mixing (softness)"},
    "contact_surface_layer": {"type": "number", "minimum": 0, "maximum": 0.01, "default": 0.0001,
      "description": "penetration in m allowed without correction"},
    "merge_locked_joints": {"type": "boolean", "default": true,
      "description": "build bodies joined by locked joints as one ODE body"}
  }
})json";

OdeParameters parse_parameters(const nlohmann::json& params) {
  static const nlohmann::json schema = nlohmann::json::parse(kParametersSchema);
  const nlohmann::json complete = with_schema_defaults(schema, params);
  OdeParameters p;
  read_fields(complete, p);
  p.direct_solver = complete.at("solver").get<std::string>() == "direct";
  return p;
}

}  // namespace morphodev::ode
