// The Simulation contract that the base class states once (sdk/include/morphodev/physics.hpp):
// target count, bad targets and the blow-up rule, checked on the backend under test.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "conformance_context.hpp"
#include "robot_fixtures.hpp"

using namespace morphodev;
using namespace morphodev::conformance;

namespace {

// The 0.2 x 0.2 x 0.1 m block at rest, centre at height z, turned by `angle` about x.
RobotInstance block_at(double z, double angle, bool on_ground = true) {
  RobotInstance r = sliding_box({0, 0, 0});
  r.bodies[0].pose.position[2] = z;
  r.bodies[0].pose.orientation = {std::cos(angle / 2), std::sin(angle / 2), 0.0, 0.0};
  r.bodies[0].collides_with_ground = on_ground;
  return r;
}

}  // namespace

TEST_CASE("a wrong number of targets is refused and the simulation stays usable",
          "[physics][contract]") {
  const RobotInstance robot = quadruped_robot(0.0);
  auto sim = simulate(robot);
  CHECK_THROWS_AS(sim->set_targets({0.1}), std::invalid_argument);
  CHECK_THROWS_AS(sim->set_targets(std::vector<double>(robot.controlled.size() + 1, 0.0)),
                  std::invalid_argument);
  sim->set_targets(std::vector<double>(robot.controlled.size(), 0.1));
  CHECK(run_steps(*sim, 10).sane);
}

TEST_CASE("an infinite target breaks the simulation at once, before any step",
          "[physics][contract]") {
  const RobotInstance robot = quadruped_robot(0.0);
  auto sim = simulate(robot);
  std::vector<double> targets(robot.controlled.size(), 0.0);
  targets.back() = std::numeric_limits<double>::infinity();
  sim->set_targets(targets);
  CHECK_FALSE(sim->observe().sane);
  const Observation& o = run_steps(*sim, 3);
  CHECK_FALSE(o.sane);
  CHECK(o.time == Approx(0.015).margin(1e-12));  // time still advances
}

TEST_CASE("blown up means a box corner 5 cm under the ground, not a centre of mass",
          "[physics][contract]") {
  // Turned 45 degrees, the block's lowest corner is 0.106 m below its centre.
  const double reach = 0.1 * std::sqrt(0.5) + 0.05 * std::sqrt(0.5);
  // Centre above the ground, corner 6 cm under it: broken at the start.
  CHECK_FALSE(simulate(block_at(reach - 0.06, kPi / 4))->observe().sane);
  // The same depth in a body that does not collide with the ground is fine.
  CHECK(simulate(block_at(reach - 0.06, kPi / 4, false))->observe().sane);
  // Flat, centre 4 cm under the ground (corners 9 cm): broken, whatever the centre says.
  CHECK_FALSE(simulate(block_at(-0.04, 0.0))->observe().sane);
  // Flat, corners 4 cm under the ground: not yet a blow-up.
  CHECK(simulate(block_at(0.01, 0.0))->observe().sane);
}

TEST_CASE("a body faster than 50 m/s is a blow-up, one slower is not", "[physics][contract]") {
  const auto flying = [](double speed) {
    RobotInstance r = block_at(1.0, 0.0, false);  // free flight, no contact
    r.bodies[0].initial_velocity = {speed, 0.0, 0.0};
    return r;
  };
  CHECK(run_steps(*simulate(flying(45.0)), 2).sane);
  CHECK_FALSE(run_steps(*simulate(flying(55.0)), 2).sane);
}
