/// @file
/// The physics.ode plugin: its backend class and its registration.

#include <memory>

#include "morphodev/plugin.hpp"
#include "morphodev/reference_loop.hpp"
#include "ode_bare_loop.hpp"
#include "ode_parameters.hpp"
#include "ode_runtime.hpp"
#include "ode_simulation.hpp"

namespace morphodev::ode {

/// The ODE physics backend, with its bare reference loop. Immutable after construction, so
/// create() and run_reference() are thread-safe.
class OdeBackend final : public PhysicsBackend, public ReferenceLoop {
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

  /// Names the loop for `morphodev bench physics`.
  std::string reference_name() const override { return "bare ODE loop"; }

  /// One evaluation as straight ODE calls (ode_bare_loop.hpp).
  Vec3 run_reference(const RobotInstance& robot, const ReferenceRun& run) const override {
    prepare_thread();
    return bare_evaluation(robot, parameters_, run);
  }

 private:
  OdeParameters parameters_;
};

}  // namespace morphodev::ode

MORPHODEV_REGISTER_PLUGIN(morphodev::ode::OdeBackend, "physics.ode", "1.0.0",
                          morphodev::ode::kParametersSchema,
                          "Open Dynamics Engine: boxes, hinge/slider servos, ground contact")
