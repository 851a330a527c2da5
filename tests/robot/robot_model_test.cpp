#include <catch2/catch.hpp>

#include "morphodev/errors.hpp"
#include "robot_test_support.hpp"

using morphodev::InputError;
using morphodev::RobotModel;
using robot_test::quadruped;

TEST_CASE("the quadruped file loads with 13 bodies, 12 joints and 8 controlled joints") {
  const morphodev::RobotInstance robot = quadruped().resolve({});
  CHECK(quadruped().name() == "quadruped_8dof_v0");
  CHECK(robot.bodies.size() == 13);
  CHECK(robot.joints.size() == 12);
  REQUIRE(robot.controlled.size() == 8);
  CHECK(robot.bodies[0].name == "torso");
}

TEST_CASE("the quadruped's controller outputs follow the study's order") {
  const morphodev::RobotInstance robot = quadruped().resolve({});
  const char* expected[] = {"arm0", "leg0", "arm1", "leg1", "arm3", "leg3", "arm4", "leg4"};
  for (std::size_t i = 0; i < 8; ++i) {
    CHECK(robot.joints[robot.controlled[i].joint].name == expected[i]);
    CHECK_FALSE(robot.joints[robot.controlled[i].joint].locked);
  }
}

TEST_CASE("the quadruped's morphology parameters have the study's defaults and ranges") {
  const auto& specs = quadruped().morphology_parameters();
  REQUIRE(specs.size() == 2);
  CHECK(specs[0].name == "leg_extension");
  CHECK(specs[0].default_value == Approx(0.075));
  CHECK(specs[0].min == Approx(0.0));
  CHECK(specs[0].max == Approx(0.1));
  CHECK(specs[1].name == "motion_range_scale");
  CHECK(specs[1].min == Approx(0.1));
  const morphodev::MorphologyParameters defaults = quadruped().defaults();
  CHECK(defaults.at("leg_extension") == Approx(0.075));
  CHECK(defaults.at("motion_range_scale") == Approx(1.0));
}

TEST_CASE("joint trees are rooted at body 0 even when the root is not listed first") {
  const morphodev::RobotInstance robot =
      RobotModel::from_json(robot_test::two_body_robot("revolute"), "pair.json").resolve({});
  REQUIRE(robot.bodies[0].name == "base");
  const morphodev::JointInstance& j = robot.joints[robot_test::joint_index(robot, "j")];
  CHECK(robot.bodies[j.parent].name == "base");
  CHECK(robot.bodies[j.child].name == "link");
  CHECK(robot.bodies[robot.tracked_point.body].name == "tip");
}

TEST_CASE("joint axes are normalised") {
  const morphodev::RobotInstance robot =
      RobotModel::from_json(robot_test::two_body_robot("revolute"), "pair.json").resolve({});
  const morphodev::Vec3 axis = robot.joints[robot_test::joint_index(robot, "j")].axis;
  CHECK(axis[2] == Approx(1.0));
  CHECK(axis[0] == Approx(0.0));
}

TEST_CASE("a robot file with several problems reports all of them") {
  nlohmann::json document = robot_test::two_body_robot("revolute");
  document["joints"][0]["parent"] = "nowhere";
  document["controlled_joints"] = {"k", "missing"};
  document["tracked_point"]["body"] = "ghost";
  const std::vector<morphodev::Problem> problems = RobotModel::check(document, "pair.json");
  auto has = [&](const std::string& pointer) {
    for (const auto& p : problems) {
      if (p.pointer == pointer) return true;
    }
    return false;
  };
  CHECK(has("/joints/0/parent"));
  CHECK(has("/controlled_joints/1"));
  CHECK(has("/tracked_point/body"));
  CHECK_THROWS_AS(RobotModel::from_json(document, "pair.json"), InputError);
}

TEST_CASE("a missing robot file is an input error") {
  CHECK_THROWS_AS(RobotModel::load(std::string(MORPHODEV_BINARY_DIR) + "/no-such-robot.json"),
                  InputError);
}
