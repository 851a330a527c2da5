#include <filesystem>
#include <vector>

#include <catch2/catch.hpp>

#include "morphodev/physics.hpp"
#include "morphodev/plugin_registry.hpp"
#include "robot_test_support.hpp"

using morphodev::Observation;
using morphodev::PhysicsBackend;
using morphodev::PluginKind;
using morphodev::RobotInstance;

namespace {

/// physics.ode from this build, or nullptr when it was not built.
std::shared_ptr<PhysicsBackend> ode() {
  static const morphodev::PluginRegistry registry = morphodev::PluginRegistry::discover(
      {std::filesystem::path(MORPHODEV_BINARY_DIR) / "plugins"});
  if (registry.find("physics.ode") == nullptr) return nullptr;
  const nlohmann::json params = registry.resolve_parameters(
      PluginKind::kPhysics, "physics.ode", nlohmann::json::object(), "", "/physics");
  return registry.create<PhysicsBackend>("physics.ode", params);
}

}  // namespace

TEST_CASE("the quadruped stands on its feet in physics.ode at both ends of the extension") {
  const std::shared_ptr<PhysicsBackend> backend = ode();
  if (!backend) {
    WARN("physics.ode not built; skipped");
    return;
  }
  for (const double e : {0.0, 0.075}) {
    const RobotInstance robot = robot_test::quadruped().resolve({{"leg_extension", e}});
    auto simulation = backend->create(robot, morphodev::PhysicsSettings{});
    simulation->set_targets(std::vector<double>(robot.controlled.size(), 0.0));
    for (int i = 0; i < 600; ++i) simulation->step();  // 3 s
    const Observation& o = simulation->observe();
    REQUIRE(o.sane);
    // Standing height 0.100 m + e; a collapsed robot would lie far lower.
    CHECK(o.bodies[0].pose.position[2] > 0.090 + e);
    CHECK(o.bodies[0].pose.position[2] < 0.105 + e);
    CHECK(morphodev::world_point(o, robot.tracked_point)[0] == Approx(0.15).margin(0.01));
  }
}

TEST_CASE("an arm servo sweeps most of its range within one 100 ms control step") {
  const std::shared_ptr<PhysicsBackend> backend = ode();
  if (!backend) {
    WARN("physics.ode not built; skipped");
    return;
  }
  const RobotInstance robot = robot_test::quadruped().resolve({});
  auto simulation = backend->create(robot, morphodev::PhysicsSettings{});
  std::vector<double> targets(robot.controlled.size(), 0.0);
  simulation->set_targets(targets);
  for (int i = 0; i < 200; ++i) simulation->step();
  targets[0] = robot.controlled[0].upper;  // arm0 to +90 degrees
  simulation->set_targets(targets);
  const int arm0 = robot.controlled[0].joint;
  const double before = simulation->observe().joint_positions[arm0];
  for (int i = 0; i < 20; ++i) simulation->step();  // 100 ms
  const double after = simulation->observe().joint_positions[arm0];
  CHECK(after - before > 0.6 * (robot.controlled[0].upper - before));
}
