/// @file
/// The physics.mujoco plugin: its backend class and its registration.

#include <memory>
#include <mutex>

#include <mujoco/mujoco.h>

#include "morphodev/plugin.hpp"
#include "mujoco_parameters.hpp"
#include "mujoco_simulation.hpp"

namespace morphodev::mujoco {

/// The MuJoCo physics backend. create() is thread-safe (the model cache locks).
class MujocoBackend final : public PhysicsBackend {
 public:
  /// Takes the parameters validated and completed by the registry.
  explicit MujocoBackend(const nlohmann::json& params) : parameters_(read_parameters(params)) {
    // MuJoCo prints warnings (and resets the data); the simulation reads the counters instead.
    static std::once_flag quiet;
    std::call_once(quiet, [] { mju_user_warning = [](const char*) {}; });
  }

  /// Fresh data with the robot at its start pose, on the robot's compiled model.
  std::unique_ptr<Simulation> create(const RobotInstance& robot,
                                     const PhysicsSettings& settings) const override {
    return std::make_unique<MujocoSimulation>(
        robot, settings, models_.get(robot_mjcf(robot, settings, parameters_)), parameters_);
  }

 private:
  MujocoParameters parameters_;
  mutable ModelCache models_;
};

}  // namespace morphodev::mujoco

MORPHODEV_REGISTER_PLUGIN(
    morphodev::mujoco::MujocoBackend, "physics.mujoco", "1.0.0",
    morphodev::mujoco::kParametersSchema,
    "MuJoCo 2.2: boxes and cylinders, hinge/slide servos, held joints, soft contact")
