#pragma once

/// @file
/// The physics.simbody backend: builds SimbodySimulation objects.

#include <memory>

#include <nlohmann/json.hpp>

#include "morphodev/physics.hpp"
#include "simbody_parameters.hpp"
#include "simbody_simulation.hpp"

namespace morphodev::simbody {

/// Simbody physics: compliant sphere contacts at box corners, servo torques as mobility forces,
/// fixed-step integration. Immutable after construction, so create() is thread-safe.
class SimbodyBackend final : public PhysicsBackend {
 public:
  /// From validated parameters (see kParametersSchema).
  /// @throws InputError when a parameter is out of range.
  explicit SimbodyBackend(const nlohmann::json& params) : params_(parse_parameters(params)) {}

  /// A new simulation with its own Simbody system.
  std::unique_ptr<Simulation> create(const RobotInstance& robot,
                                     const PhysicsSettings& settings) const override {
    return std::make_unique<SimbodySimulation>(robot, settings, params_);
  }

  /// The typed parameters in use.
  const SimbodyParameters& parameters() const { return params_; }

 private:
  SimbodyParameters params_;
};

}  // namespace morphodev::simbody
