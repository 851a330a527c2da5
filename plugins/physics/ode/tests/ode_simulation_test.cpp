#include <catch2/catch.hpp>
#include <stdexcept>

#include "ode_parameters.hpp"
#include "ode_runtime.hpp"
#include "ode_simulation.hpp"
#include "robot_fixtures.hpp"

using namespace morphodev;

namespace {

Observation stand(const RobotInstance& robot, bool merge, int steps) {
  ode::OdeParameters p;
  p.merge_locked_joints = merge;
  p.direct_solver = true;  // exact solves, so that only the model differs
  ode::OdeSimulation sim(robot, PhysicsSettings{}, p);
  sim.set_targets(std::vector<double>(robot.controlled.size(), 0.2));
  for (int i = 0; i < steps; ++i) sim.step();
  return sim.observe();
}

}  // namespace

TEST_CASE("ode simulation: merging locked joints keeps every body's observed pose", "[ode]") {
  const RobotInstance robot = conformance::quadruped(0.05);
  const Observation merged = stand(robot, true, 20);
  const Observation separate = stand(robot, false, 20);
  double worst = 0.0;
  for (size_t b = 0; b < robot.bodies.size(); ++b) {
    for (size_t k = 0; k < 3; ++k) {
      worst = std::max(
          worst, std::abs(merged.bodies[b].pose.position[k] - separate.bodies[b].pose.position[k]));
    }
  }
  CHECK(worst < 0.0002);  // same motion within 0.2 mm after 0.1 s (fixed joints are compliant)
  CHECK(merged.sane);
  CHECK(separate.sane);
}

TEST_CASE("ode simulation: QuickStep draws from per-simulation random numbers", "[ode]") {
  CHECK(ode::random_is_per_simulation());
}

TEST_CASE("ode simulation: robots that cannot be built are refused", "[ode]") {
  RobotInstance bad = conformance::quadruped(0.0);
  bad.bodies[2].mass = 0.0;
  CHECK_THROWS_AS(ode::OdeSimulation(bad, PhysicsSettings{}, {}), std::invalid_argument);
  RobotInstance loop = conformance::quadruped(0.0);
  loop.joints[0].child = 0;
  CHECK_THROWS_AS(ode::OdeSimulation(loop, PhysicsSettings{}, {}), std::invalid_argument);
  const RobotInstance good = conformance::quadruped(0.0);
  ode::OdeSimulation sim(good, PhysicsSettings{}, {});
  CHECK_THROWS_AS(sim.set_targets({1.0}), std::invalid_argument);
}
