#include <catch2/catch.hpp>
#include <stdexcept>

#include "ode_parameters.hpp"
#include "ode_runtime.hpp"
#include "ode_simulation.hpp"
#include "robot_fixtures.hpp"

using namespace morphodev;

namespace {

Observation stand(const RobotInstance& robot, bool merge, int steps) {
  ode::OdeParameters p = ode::parse_parameters({});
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
  CHECK_THROWS_AS(ode::OdeSimulation(bad, PhysicsSettings{}, ode::parse_parameters({})),
                  std::invalid_argument);
  RobotInstance loop = conformance::quadruped(0.0);
  loop.joints[0].child = 0;
  CHECK_THROWS_AS(ode::OdeSimulation(loop, PhysicsSettings{}, ode::parse_parameters({})),
                  std::invalid_argument);
  const RobotInstance good = conformance::quadruped(0.0);
  ode::OdeSimulation sim(good, PhysicsSettings{}, ode::parse_parameters({}));
  CHECK_THROWS_AS(sim.set_targets({1.0}), std::invalid_argument);
}

TEST_CASE("ode simulation: the robot's self_collision makes unjoined robot bodies collide",
          "[ode]") {
  // Two free boxes, one 0.3 m above the other: with self-collision the top one lands on the
  // bottom one (centre at 0.15 m), without it falls through to the ground (0.05 m).
  RobotInstance stack = conformance::sliding_box({0, 0, 0});
  stack.bodies.push_back(conformance::box("top", {0.2, 0.2, 0.1}, 1.0, {0.0, 0.0, 0.35}));
  const auto top_height = [&](bool self_collision) {
    RobotInstance robot = stack;
    robot.self_collision = self_collision;
    ode::OdeSimulation sim(robot, PhysicsSettings{}, ode::parse_parameters({}));
    for (int i = 0; i < 300; ++i) sim.step();
    return sim.observe().bodies[1].pose.position[2];
  };
  CHECK(top_height(true) == Approx(0.15).margin(0.005));
  CHECK(top_height(false) == Approx(0.05).margin(0.005));
}
