#include <cmath>

#include <catch2/catch.hpp>

#include "morphodev/errors.hpp"
#include "robot_test_support.hpp"

using morphodev::InputError;
using morphodev::RobotInstance;
using morphodev::RobotModel;
using robot_test::body_index;
using robot_test::joint_index;
using robot_test::quadruped;

namespace {

const double kPi = std::acos(-1.0);

double bottom_of(const RobotInstance& robot, const std::string& body) {
  const morphodev::BodyInstance& b = robot.bodies[body_index(robot, body)];
  return b.pose.position[2] - b.size[2] / 2.0;
}

}  // namespace

TEST_CASE("the start height rises with the leg extension") {
  for (const double e : {0.0, 0.0375, 0.075}) {
    const RobotInstance robot = quadruped().resolve({{"leg_extension", e}});
    CHECK(robot.bodies[0].pose.position[2] == Approx(0.105 + e));
  }
}

TEST_CASE("the feet move down by the extension and start 5 mm above the ground") {
  for (const double e : {0.0, 0.0375, 0.075, 0.0925}) {
    const RobotInstance robot = quadruped().resolve({{"leg_extension", e}});
    const double torso = robot.bodies[0].pose.position[2];
    for (const char* limb : {"0", "1", "3", "4"}) {
      const std::string foot = std::string("foot") + limb;
      const std::string leg = std::string("leg") + limb;
      const morphodev::Vec3 p = robot.bodies[body_index(robot, foot)].pose.position;
      CHECK(p[2] == Approx(torso - 0.075 - e));
      CHECK(bottom_of(robot, foot) == Approx(0.005).margin(1e-12));
      // The leg segment does not move with the extension.
      CHECK(robot.bodies[body_index(robot, leg)].pose.position[2] == Approx(torso - 0.025));
    }
    const morphodev::Vec3 foot0 = robot.bodies[body_index(robot, "foot0")].pose.position;
    CHECK(foot0[0] == Approx(0.125));
    CHECK(foot0[1] == Approx(0.125));
    const morphodev::Vec3 foot4 = robot.bodies[body_index(robot, "foot4")].pose.position;
    CHECK(foot4[0] == Approx(-0.125));
    CHECK(foot4[1] == Approx(-0.125));
  }
}

TEST_CASE("the locked prismatic joints' limits are relative to the extension") {
  for (const double e : {0.0, 0.0375, 0.075, 0.0925}) {
    const RobotInstance robot = quadruped().resolve({{"leg_extension", e}});
    for (const char* name : {"ext0", "ext1", "ext3", "ext4"}) {
      const morphodev::JointInstance& joint = robot.joints[joint_index(robot, name)];
      CHECK(joint.locked);
      CHECK(joint.type == morphodev::JointType::kPrismatic);
      CHECK(joint.lower == Approx(-e).margin(1e-12));
      CHECK(joint.upper == Approx(0.1 - e).margin(1e-12));
      // The anchor sits on the leg segment (parent side), raised by the start height only.
      CHECK(joint.anchor[2] == Approx(0.105 + e - 0.05));
    }
  }
}

TEST_CASE("joint anchors are in world coordinates at the start pose") {
  const RobotInstance robot = quadruped().resolve({{"leg_extension", 0.0375}});
  const morphodev::JointInstance& arm3 = robot.joints[joint_index(robot, "arm3")];
  CHECK(arm3.anchor[0] == Approx(0.125));
  CHECK(arm3.anchor[1] == Approx(-0.075));
  CHECK(arm3.anchor[2] == Approx(0.1425));
  CHECK(arm3.servo.gain == Approx(50.0));
  CHECK(arm3.servo.max_effort == Approx(2.0));
  CHECK(arm3.servo.max_speed == Approx(15.0));
}

TEST_CASE("the motion range scale halves the controlled joints' target ranges") {
  const RobotInstance robot = quadruped().resolve({{"motion_range_scale", 0.5}});
  for (const morphodev::TargetRange& range : robot.controlled) {
    CHECK(range.lower == Approx(-kPi / 4));
    CHECK(range.upper == Approx(kPi / 4));
    // The joint limits themselves (+-100 degrees) do not change.
    CHECK(robot.joints[range.joint].lower == Approx(-kPi * 100.0 / 180.0));
  }
}

TEST_CASE("a motion range scale of 1.1 widens the target range to +-99 degrees") {
  const RobotInstance robot = quadruped().resolve({{"motion_range_scale", 1.1}});
  for (const morphodev::TargetRange& range : robot.controlled) {
    CHECK(range.lower == Approx(-1.1 * kPi / 2));
    CHECK(range.upper == Approx(1.1 * kPi / 2));
  }
}

TEST_CASE("a motion range scale above the limits is clamped to the joint limits") {
  const RobotInstance robot = quadruped().resolve({{"motion_range_scale", 1.5}});
  for (const morphodev::TargetRange& range : robot.controlled) {
    CHECK(range.lower == Approx(-kPi * 100.0 / 180.0));
    CHECK(range.upper == Approx(kPi * 100.0 / 180.0));
  }
}

TEST_CASE("parameters not named take their defaults") {
  const RobotInstance robot = quadruped().resolve({{"motion_range_scale", 0.5}});
  CHECK(robot.bodies[0].pose.position[2] == Approx(0.105 + 0.075));
}

TEST_CASE("an unknown morphology parameter is an input error") {
  CHECK_THROWS_AS(quadruped().resolve({{"leg_length", 0.1}}), InputError);
}

TEST_CASE("a morphology value outside its range is an input error") {
  CHECK_THROWS_AS(quadruped().resolve({{"leg_extension", 0.11}}), InputError);
  CHECK_THROWS_AS(quadruped().resolve({{"leg_extension", -0.01}}), InputError);
  CHECK_THROWS_AS(quadruped().resolve({{"motion_range_scale", 0.05}}), InputError);
  CHECK_THROWS_AS(quadruped().resolve({{"leg_extension", std::nan("")}}), InputError);
}

TEST_CASE("the tracked point is the head on the torso") {
  const RobotInstance robot = quadruped().resolve({});
  CHECK(robot.tracked_point.body == 0);
  CHECK(robot.tracked_point.offset[0] == Approx(0.15));
}

TEST_CASE("a locked revolute joint turns its subtree about its axis") {
  const RobotModel model = RobotModel::from_json(robot_test::two_body_robot("revolute"), "pair");
  const RobotInstance robot = model.resolve({{"p", kPi / 2}});
  const morphodev::BodyInstance& link = robot.bodies[body_index(robot, "link")];
  const morphodev::BodyInstance& tip = robot.bodies[body_index(robot, "tip")];
  CHECK(link.pose.position[0] == Approx(0.0).margin(1e-12));
  CHECK(link.pose.position[1] == Approx(1.0));
  CHECK(link.pose.position[2] == Approx(0.5));
  CHECK(tip.pose.position[1] == Approx(2.0));
  // Rotation by 90 degrees about z: w = cos(45 deg), z = sin(45 deg).
  CHECK(tip.pose.orientation[0] == Approx(std::sqrt(0.5)));
  CHECK(tip.pose.orientation[3] == Approx(std::sqrt(0.5)));
  const morphodev::JointInstance& k = robot.joints[joint_index(robot, "k")];
  CHECK(k.anchor[1] == Approx(1.5));
  CHECK(k.axis[0] == Approx(-1.0));
  const morphodev::JointInstance& j = robot.joints[joint_index(robot, "j")];
  CHECK(j.lower == Approx(-2 - kPi / 2));
}

TEST_CASE("a locked prismatic joint moves its subtree along its axis") {
  const RobotModel model = RobotModel::from_json(robot_test::two_body_robot("prismatic"), "pair");
  const RobotInstance robot = model.resolve({{"p", 0.25}});
  CHECK(robot.bodies[body_index(robot, "link")].pose.position[2] == Approx(0.75));
  CHECK(robot.bodies[body_index(robot, "tip")].pose.position[2] == Approx(0.75));
  CHECK(robot.bodies[body_index(robot, "base")].pose.position[2] == Approx(0.5));
  CHECK(robot.joints[joint_index(robot, "k")].anchor[2] == Approx(0.75));
}
