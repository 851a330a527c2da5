#include "ode_parameters.hpp"

#include <cmath>
#include <string>

#include "morphodev/errors.hpp"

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

namespace {

constexpr const char* kFile = "physics.ode parameters";

[[noreturn]] void fail(const std::string& key, const std::string& expected) {
  throw InputError(kFile, "/" + key, expected);
}

double read_number(const nlohmann::json& params, const std::string& key, double fallback, double lo,
                   double hi, bool lo_open = false) {
  const auto it = params.find(key);
  if (it == params.end()) return fallback;
  if (!it->is_number()) fail(key, "a number");
  const double value = it->get<double>();
  const bool low_ok = lo_open ? value > lo : value >= lo;
  if (!std::isfinite(value) || !low_ok || value > hi) {
    fail(key, "a number in " + std::string(lo_open ? "(" : "[") + std::to_string(lo) + ", " +
                  std::to_string(hi) + "], got " + it->dump());
  }
  return value;
}

int read_integer(const nlohmann::json& params, const std::string& key, int fallback, int lo,
                 int hi) {
  const auto it = params.find(key);
  if (it == params.end()) return fallback;
  if (!it->is_number_integer()) fail(key, "an integer");
  const auto value = it->get<long long>();
  if (value < lo || value > hi) {
    fail(key, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                  it->dump());
  }
  return static_cast<int>(value);
}

bool read_bool(const nlohmann::json& params, const std::string& key, bool fallback) {
  const auto it = params.find(key);
  if (it == params.end()) return fallback;
  if (!it->is_boolean()) fail(key, "true or false");
  return it->get<bool>();
}

}  // namespace

OdeParameters parse_parameters(const nlohmann::json& params) {
  if (params.is_null()) return OdeParameters{};
  if (!params.is_object()) throw InputError(kFile, "", "an object of parameters");
  static const char* const known[] = {
      "solver",         "solver_iterations",  "sor",         "erp",         "cfm",
      "friction",       "max_contacts",       "contact_erp", "contact_cfm", "contact_surface_layer",
      "merge_locked_joints"};
  for (const auto& item : params.items()) {
    bool found = false;
    for (const char* name : known) found = found || item.key() == name;
    if (!found) fail(item.key(), "no such parameter of physics.ode");
  }
  const double inf = HUGE_VAL;
  OdeParameters p;
  if (const auto it = params.find("solver"); it != params.end()) {
    if (!it->is_string() || (*it != "quickstep" && *it != "direct")) {
      fail("solver", "\"quickstep\" or \"direct\"");
    }
    p.direct_solver = *it == "direct";
  }
  p.solver_iterations = read_integer(params, "solver_iterations", p.solver_iterations, 1, 1000);
  p.sor = read_number(params, "sor", p.sor, 0.0, 2.0, true);
  p.erp = read_number(params, "erp", p.erp, 0.0, 1.0);
  p.cfm = read_number(params, "cfm", p.cfm, 0.0, 1.0);
  p.friction = read_number(params, "friction", p.friction, 0.0, inf);
  p.max_contacts = read_integer(params, "max_contacts", p.max_contacts, 1, 64);
  p.contact_erp = read_number(params, "contact_erp", p.contact_erp, 0.0, 1.0);
  p.contact_cfm = read_number(params, "contact_cfm", p.contact_cfm, 0.0, 1.0);
  p.contact_surface_layer =
      read_number(params, "contact_surface_layer", p.contact_surface_layer, 0.0, 0.01);
  p.merge_locked_joints = read_bool(params, "merge_locked_joints", p.merge_locked_joints);
  return p;
}

}  // namespace morphodev::ode
