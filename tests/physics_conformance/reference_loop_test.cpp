// The optional ReferenceLoop interface: a backend that offers a bare reference loop (found with
// dynamic_cast on the plugin object, as `morphodev bench physics` finds it) reproduces the
// trajectory of its own simulations bit for bit.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "conformance_context.hpp"
#include "morphodev/reference_loop.hpp"

using namespace morphodev;
using namespace morphodev::conformance;

TEST_CASE("a backend's reference loop reproduces its simulation bit for bit", "[reference]") {
  const std::shared_ptr<PhysicsBackend> physics = backend();
  const auto* reference = dynamic_cast<const ReferenceLoop*>(physics.get());
  if (plugin_name() == "physics.ode") REQUIRE(reference != nullptr);  // it offers one
  if (reference == nullptr) {
    SUCCEED(plugin_name() << " offers no reference loop");
    return;
  }
  const RobotInstance robot = quadruped_robot(0.05);
  ReferenceRun run;
  run.warmup_steps = 5;
  run.steps_per_control = 20;
  for (int k = 0; k < 10; ++k) {  // each controlled joint swept through its range
    std::vector<double> row;
    for (size_t j = 0; j < robot.controlled.size(); ++j) {
      const TargetRange& r = robot.controlled[j];
      row.push_back(r.lower + (0.5 + 0.5 * std::sin(0.9 * k + double(j))) * (r.upper - r.lower));
    }
    run.targets.push_back(row);
  }
  auto sim = physics->create(robot, run.settings);
  sim->set_targets(std::vector<double>(robot.controlled.size(), 0.0));
  run_steps(*sim, run.warmup_steps);
  for (const auto& row : run.targets) {
    sim->set_targets(row);
    run_steps(*sim, run.steps_per_control);
  }
  const Vec3 engine = sim->observe().bodies.at(0).pose.position;
  const Vec3 bare = reference->run_reference(robot, run);
  INFO(reference->reference_name());
  CHECK(std::abs(engine[0]) + std::abs(engine[1]) > 1e-6);  // the robot moved
  for (size_t k = 0; k < 3; ++k) CHECK(bare[k] == engine[k]);
}
