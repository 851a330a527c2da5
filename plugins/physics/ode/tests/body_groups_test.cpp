#include <catch2/catch.hpp>

#include "body_groups.hpp"
#include "robot_fixtures.hpp"

using namespace morphodev;

TEST_CASE("body groups: locked joints merge leg and foot, one group per rigid part", "[ode]") {
  const RobotInstance robot = conformance::quadruped(0.05);
  const ode::BodyGroups merged = ode::group_bodies(robot, true);
  CHECK(merged.groups.size() == 9);  // torso, 4 arms, 4 leg+foot pairs
  const ode::BodyGroups separate = ode::group_bodies(robot, false);
  CHECK(separate.groups.size() == robot.bodies.size());
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    CHECK(merged.merged_joint[j] == robot.joints[j].locked);
  }
}

TEST_CASE("body groups: members' offsets rebuild every start position", "[ode]") {
  RobotInstance robot = conformance::quadruped(0.05);
  robot.bodies[3].pose.orientation = {0.8, 0.6, 0.0, 0.0};  // a rotated foot
  const ode::BodyGroups groups = ode::group_bodies(robot, true);
  double worst = 0.0;
  for (size_t b = 0; b < robot.bodies.size(); ++b) {
    const ode::GroupMember& m = groups.members[b];
    const ode::BodyGroup& g = groups.groups[static_cast<size_t>(m.group)];
    const Vec3 d = rotate(g.pose.orientation, m.offset);
    const Quaternion q = multiply(g.pose.orientation, m.rotation);
    for (size_t k = 0; k < 3; ++k) {
      worst =
          std::max(worst, std::abs(g.pose.position[k] + d[k] - robot.bodies[b].pose.position[k]));
    }
    for (size_t k = 0; k < 4; ++k) {
      worst = std::max(worst, std::abs(q[k] - robot.bodies[b].pose.orientation[k]));
    }
  }
  CHECK(worst < 1e-12);
}
