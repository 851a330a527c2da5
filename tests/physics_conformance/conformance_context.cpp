#include "conformance_context.hpp"

#include <filesystem>

#include "morphodev/plugin_registry.hpp"
#include "robot_fixtures.hpp"

#if __has_include("morphodev/robot_model.hpp")
#include "morphodev/robot_model.hpp"
#define MORPHODEV_CONFORMANCE_HAS_ROBOT_MODEL 1
#endif

namespace morphodev::conformance {

namespace {

std::string& name_storage() {
  static std::string name = "physics.ode";
  return name;
}

const PluginRegistry& registry() {
  static const PluginRegistry r =
      PluginRegistry::discover({std::filesystem::path(MORPHODEV_BINARY_DIR "/plugins")});
  return r;
}

std::string& robot_storage() {
  static std::string file = MORPHODEV_SOURCE_DIR "/experiments/robots/quadruped_8dof.json";
  return file;
}

}  // namespace

void set_robot_file(const std::string& file) {
  robot_storage() = file;
}

void set_plugin_name(const std::string& name) {
  name_storage() = name;
}

const std::string& plugin_name() {
  return name_storage();
}

std::shared_ptr<PhysicsBackend> backend(const nlohmann::json& params) {
  const nlohmann::json resolved = registry().resolve_parameters(
      PluginKind::kPhysics, plugin_name(), params, "physics conformance", "/physics");
  return registry().create<PhysicsBackend>(plugin_name(), resolved);
}

std::unique_ptr<Simulation> simulate(const RobotInstance& robot, const nlohmann::json& params,
                                     const PhysicsSettings& settings) {
  return backend(params)->create(robot, settings);
}

double predicted_held_sag(double load, const ServoInstance& servo) {
  const nlohmann::json p = registry().resolve_parameters(PluginKind::kPhysics, plugin_name(),
                                                         nlohmann::json::object(),
                                                         "physics conformance", "/physics");
  if (p.contains("servo_velocity_gain_linear")) {
    return load / (p.at("servo_velocity_gain_linear").get<double>() * servo.gain);
  }
  return p.value("cfm", 0.0) * load / servo.gain;
}

const Observation& run_steps(Simulation& simulation, int count) {
  for (int i = 0; i < count; ++i) simulation.step();
  return simulation.observe();
}

RobotInstance quadruped_robot(double extension, double range_scale) {
#ifdef MORPHODEV_CONFORMANCE_HAS_ROBOT_MODEL
  if (std::filesystem::exists(robot_storage())) {
    return RobotModel::load(robot_storage())
        .resolve({{"leg_extension", extension}, {"motion_range_scale", range_scale}});
  }
#endif
  return quadruped(extension, range_scale);
}

std::string quadruped_source() {
#ifdef MORPHODEV_CONFORMANCE_HAS_ROBOT_MODEL
  if (std::filesystem::exists(robot_storage())) return "robot file";
#endif
  return "fixture";
}

}  // namespace morphodev::conformance
