#pragma once

/// @file
/// Parameters of the physics.ode plugin: their JSON Schema and their typed form.

#include <nlohmann/json.hpp>

namespace morphodev::ode {

/// JSON Schema (draft 7) of the plugin parameters; every property has a default.
extern const char* const kParametersSchema;

/// The plugin parameters, typed. Defaults let the quadruped stand still on the ground.
struct OdeParameters {
  /// Use ODE's exact (Dantzig LCP) dWorldStep instead of the iterative dWorldQuickStep.
  bool direct_solver = false;
  /// dWorldQuickStep iterations per physics step.
  int solver_iterations = 20;
  /// Successive over-relaxation factor of QuickStep (dWorldSetQuickStepW).
  double sor = 1.3;
  /// Global error reduction parameter of joints (dWorldSetERP).
  double erp = 0.2;
  /// Global constraint force mixing of joints (dWorldSetCFM).
  double cfm = 1e-5;
  /// Coulomb friction coefficient between robot and ground (friction pyramid).
  double friction = 1.0;
  /// Most contact points generated per geom pair.
  int max_contacts = 4;
  /// Error reduction parameter of contacts (softness).
  double contact_erp = 0.2;
  /// Constraint force mixing of contacts (softness).
  double contact_cfm = 1e-3;
  /// Penetration depth allowed without correction, in m (dWorldSetContactSurfaceLayer).
  double contact_surface_layer = 0.0001;
  /// Build each group of bodies joined by locked joints as one ODE body (faster).
  bool merge_locked_joints = true;
};

/// Reads the parameters; a missing key keeps its default.
/// @throws morphodev::InputError naming the parameter (JSON pointer) and what was expected.
OdeParameters parse_parameters(const nlohmann::json& params);

}  // namespace morphodev::ode
