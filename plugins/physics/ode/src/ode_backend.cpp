/// @file
/// The physics.ode plugin: its backend class and its registration.

#include <memory>

#include "morphodev/plugin.hpp"
#include "ode_parameters.hpp"
#include "ode_runtime.hpp"
#include "ode_simulation.hpp"

namespace morphodev::ode {

/// The ODE physics backend. Immutable after construction, so create() is thread-safe.
class OdeBackend final : public PhysicsBackend {
 public:
  /// Takes the validated parameters (missing keys keep their defaults).
  explicit OdeBackend(const nlohmann::json& params) : parameters_(parse_parameters(params)) {
    prepare_thread();
  }

  /// A fresh world with the robot at its start pose.
  std::unique_ptr<Simulation> create(const RobotInstance& robot,
                                     const PhysicsSettings& settings) const override {
    return std::make_unique<OdeSimulation>(robot, settings, parameters_);
  }

 private:
  OdeParameters parameters_;
};

}  // namespace morphodev::ode

MORPHODEV_REGISTER_PLUGIN(morphodev::ode::OdeBackend, "physics.ode", "1.0.0",
                          morphodev::ode::kParametersSchema,
                          "Open Dynamics Engine: boxes, hinge/slider servos, ground contact")
