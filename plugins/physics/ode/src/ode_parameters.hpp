#pragma once

/// @file
/// Parameters of the physics.ode plugin: their JSON Schema (the one statement of names, ranges
/// and defaults), their typed form, and the one list tying each field to its key.

#include <nlohmann/json.hpp>

namespace morphodev::ode {

/// JSON Schema (draft 7) of the plugin parameters; every property has a default.
extern const char* const kParametersSchema;

/// The plugin parameters, typed. No defaults here: they come from the schema (parse_parameters).
struct OdeParameters {
  /// Use ODE's exact (Dantzig LCP) dWorldStep instead of the iterative dWorldQuickStep.
  bool direct_solver{};
  /// dWorldQuickStep iterations per physics step.
  int solver_iterations{};
  /// Successive over-relaxation factor of QuickStep (dWorldSetQuickStepW).
  double sor{};
  /// Global error reduction parameter of joints (dWorldSetERP).
  double erp{};
  /// Global constraint force mixing of joints (dWorldSetCFM).
  double cfm{};
  /// Coulomb friction coefficient between robot and ground (friction pyramid).
  double friction{};
  /// Most contact points generated per geom pair.
  int max_contacts{};
  /// Error reduction parameter of contacts (softness).
  double contact_erp{};
  /// Constraint force mixing of contacts (softness).
  double contact_cfm{};
  /// Penetration depth allowed without correction, in m (dWorldSetContactSurfaceLayer).
  double contact_surface_layer{};
  /// Build each group of bodies joined by locked joints as one ODE body (faster).
  bool merge_locked_joints{};
};

/// Visits every field but direct_solver (the key "solver") with its key (the one field list).
template <typename P, typename Visitor>
void for_each_field(P& p, Visitor&& visit) {
  visit("solver_iterations", p.solver_iterations);
  visit("sor", p.sor);
  visit("erp", p.erp);
  visit("cfm", p.cfm);
  visit("friction", p.friction);
  visit("max_contacts", p.max_contacts);
  visit("contact_erp", p.contact_erp);
  visit("contact_cfm", p.contact_cfm);
  visit("contact_surface_layer", p.contact_surface_layer);
  visit("merge_locked_joints", p.merge_locked_joints);
}

/// Reads parameters that the registry validated; a missing key takes the schema's default
/// (parse_parameters({}) gives the defaults). Ranges are the schema's and not checked again.
/// @throws nlohmann::json::exception when a value has another type.
OdeParameters parse_parameters(const nlohmann::json& params);

}  // namespace morphodev::ode
