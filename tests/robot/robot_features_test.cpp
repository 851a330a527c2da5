#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "morphodev/errors.hpp"
#include "robot_test_support.hpp"

using morphodev::RobotInstance;
using morphodev::RobotModel;
using robot_test::body_index;
using robot_test::joint_index;

namespace {

/// Torso, a cyclic arm, a leg on a servo-held prismatic joint, and a cylinder head.
nlohmann::json featured_robot() {
  return nlohmann::json::parse(R"({
    "name": "featured", "start_height": 0.1, "self_collision": true,
    "actuator_defaults": {"type": "servo", "gain": 20, "max_torque": 2.5, "max_speed": 6.28},
    "bodies": [
      {"name": "torso", "size": [0.3, 0.15, 0.01], "mass": 2, "position": [0, 0, 0],
       "inertia": {"moments": [0.0005, 0.001, 0.015]}},
      {"name": "arm", "size": [0.02, 0.05, 0.005], "mass": 0.25, "position": [0.1, 0.1, 0],
       "inertia": {"moments": [1e-4, 2e-4, 3e-4], "frame": [0.7071067811865476, 0, 0, 0.7071067811865476]}},
      {"name": "leg", "size": [0.02, 0.005, 0.05], "mass": 0.25, "position": [0.1, 0.13, -0.02],
       "inertia": {"tensor": [2e-4, 2e-4, 1e-4, 1e-5, 0, 0]}},
      {"name": "foot", "size": [0.02, 0.005, 0.05], "mass": 0.25, "position": [0.1, 0.13, -0.07]},
      {"name": "head", "shape": "cylinder", "size": [0.02, 0.02, 0.01], "mass": 0.0031, "position": [0.16, 0, 0]}
    ],
    "joints": [
      {"name": "arm", "type": "revolute", "parent": "torso", "child": "arm", "anchor": [0.1, 0.075, 0],
       "axis": [0, 0, 1], "target_range": {"lower": -1.5, "upper": 1.5}},
      {"name": "leg", "type": "revolute", "parent": "arm", "child": "leg", "anchor": [0.1, 0.13, 0],
       "axis": [-1, 0, 0], "limits": {"lower": -2, "upper": 2}},
      {"name": "ext", "type": "prismatic", "parent": "leg", "child": "foot", "anchor": [0.1, 0.13, -0.045],
       "axis": [0, 0, -1], "limits": {"lower": 0, "upper": 0.1}, "held": true, "locked_position": 0.02,
       "actuator": {"type": "servo", "gain": 20, "max_force": 50, "max_speed": 10}},
      {"name": "neck", "type": "prismatic", "parent": "torso", "child": "head", "anchor": [0.16, 0, 0],
       "axis": [1, 0, 0], "limits": {"lower": 0, "upper": 0}, "locked": true}
    ],
    "controlled_joints": ["arm", "leg"],
    "tracked_point": {"body": "head"},
    "self_collision_exclude": [["head", "arm"]],
    "morphology_parameters": [
      {"name": "extension", "default": 0.02, "min": 0, "max": 0.1,
       "effects": [{"kind": "locked_position", "joints": ["ext"]}]}
    ]
  })");
}

}  // namespace

TEST_CASE("principal moments with a frame become the body-frame tensor R diag(m) R^T") {
  const RobotInstance robot = RobotModel::from_json(featured_robot(), "featured").resolve({});
  const morphodev::BodyInstance& arm = robot.bodies[body_index(robot, "arm")];
  REQUIRE(arm.inertia.has_value());
  // A quarter turn about z swaps the x and y moments.
  const morphodev::InertiaTensor i = *arm.inertia;
  CHECK(i[0] == Approx(2e-4));
  CHECK(i[1] == Approx(1e-4));
  CHECK(i[2] == Approx(3e-4));
  CHECK(std::abs(i[3]) < 1e-15);
  const morphodev::BodyInstance& leg = robot.bodies[body_index(robot, "leg")];
  CHECK(morphodev::body_inertia(leg)[3] == 1e-5);
}

TEST_CASE("moments that break the triangle inequality are accepted, as ODE accepts them") {
  nlohmann::json doc = featured_robot();
  doc["bodies"][1]["inertia"] = nlohmann::json::parse(R"({"moments": [1.13e-3, 3.47e-3, 5.47e-3]})");
  CHECK(RobotModel::check(doc, "f.json").empty());
}

TEST_CASE("a body without inertia gets its shape's") {
  const RobotInstance robot = RobotModel::from_json(featured_robot(), "featured").resolve({});
  const morphodev::BodyInstance& foot = robot.bodies[body_index(robot, "foot")];
  CHECK_FALSE(foot.inertia.has_value());
  const morphodev::InertiaTensor box = morphodev::body_inertia(foot);
  CHECK(box[0] == Approx(0.25 * (0.005 * 0.005 + 0.05 * 0.05) / 12));
  CHECK(box[2] == Approx(0.25 * (0.02 * 0.02 + 0.005 * 0.005) / 12));
  const morphodev::BodyInstance& head = robot.bodies[body_index(robot, "head")];
  CHECK(head.shape == morphodev::BodyShape::kCylinder);
  const morphodev::InertiaTensor cylinder = morphodev::body_inertia(head);
  CHECK(cylinder[2] == Approx(0.0031 * 0.01 * 0.01 / 2));
  CHECK(cylinder[0] == Approx(0.0031 * (3 * 0.01 * 0.01 + 0.01 * 0.01) / 12));
}

TEST_CASE("a revolute joint without limits is cyclic") {
  const RobotInstance robot = RobotModel::from_json(featured_robot(), "featured").resolve({});
  const morphodev::JointInstance& arm = robot.joints[joint_index(robot, "arm")];
  CHECK(arm.cyclic);
  CHECK(std::isinf(arm.lower));
  CHECK(arm.lower < 0);
  CHECK(std::isinf(arm.upper));
  CHECK(robot.controlled[0].lower == -1.5);
  CHECK(robot.controlled[0].upper == 1.5);
  CHECK_FALSE(robot.joints[joint_index(robot, "leg")].cyclic);
}

TEST_CASE("a held joint is placed at its position like a locked one and keeps its servo") {
  for (const double e : {0.0, 0.02, 0.07}) {
    const RobotInstance robot =
        RobotModel::from_json(featured_robot(), "featured").resolve({{"extension", e}});
    const morphodev::JointInstance& ext = robot.joints[joint_index(robot, "ext")];
    CHECK(ext.held);
    CHECK_FALSE(ext.locked);
    CHECK(ext.servo.max_effort == 50);
    CHECK(ext.servo.gain == 20);
    CHECK(ext.lower == Approx(-e));
    CHECK(ext.upper == Approx(0.1 - e));
    CHECK(robot.bodies[body_index(robot, "foot")].pose.position[2] == Approx(0.1 - 0.07 - e));
  }
}

TEST_CASE("self-collision excludes bodies joined by a joint and the listed pairs") {
  const RobotInstance robot = RobotModel::from_json(featured_robot(), "featured").resolve({});
  CHECK(robot.self_collision);
  const int torso = body_index(robot, "torso"), arm = body_index(robot, "arm");
  const int leg = body_index(robot, "leg"), foot = body_index(robot, "foot");
  const int head = body_index(robot, "head");
  CHECK_FALSE(morphodev::bodies_collide(robot, torso, arm));
  CHECK_FALSE(morphodev::bodies_collide(robot, leg, arm));
  CHECK_FALSE(morphodev::bodies_collide(robot, foot, leg));
  CHECK_FALSE(morphodev::bodies_collide(robot, head, torso));
  CHECK_FALSE(morphodev::bodies_collide(robot, arm, head));  // listed
  CHECK(morphodev::bodies_collide(robot, torso, leg));
  CHECK(morphodev::bodies_collide(robot, foot, torso));
  CHECK(morphodev::bodies_collide(robot, head, foot));
  for (const auto& pair : robot.collision_exclusions) CHECK(pair.first < pair.second);
  nlohmann::json off = featured_robot();
  off["self_collision"] = false;
  const RobotInstance apart = RobotModel::from_json(off, "off").resolve({});
  CHECK_FALSE(morphodev::bodies_collide(apart, torso, leg));
}

TEST_CASE("every problem of the new keys is reported with its pointer") {
  nlohmann::json doc = featured_robot();
  doc["bodies"][1]["inertia"] = nlohmann::json::parse(R"({"tensor": [1e-4, 1e-4, 1e-4, 2e-4, 0, 0]})");
  doc["joints"][2]["locked"] = true;
  doc["self_collision_exclude"] = nlohmann::json::parse(R"([["head", "tail"]])");
  const auto problems = RobotModel::check(doc, "f.json");
  std::string text;
  for (const auto& p : problems) text += p.pointer + ": " + p.message + "\n";
  CHECK(text.find("/bodies/1/inertia/tensor: must be positive definite") != std::string::npos);
  CHECK(text.find("/joints/2/held: a joint is either locked") != std::string::npos);
  CHECK(text.find("/self_collision_exclude/0/1: no body named \"tail\"") != std::string::npos);
}

TEST_CASE("the study's quadruped has the scene's sides, axis signs, head and start height") {
  const RobotModel model = RobotModel::load(std::string(MORPHODEV_SOURCE_DIR) +
                                            "/experiments/robots/quadruped_8dof.json");
  for (const double e : {0.0, 0.075}) {
    const RobotInstance robot = model.resolve({{"leg_extension", e}});
    CHECK(robot.self_collision);
    CHECK(robot.bodies[0].pose.position[2] == Approx(0.089 + e));
    for (const char* limb : {"0", "1", "3", "4"}) {
      const bool right = limb[0] == '0' || limb[0] == '1';
      const bool front = limb[0] == '0' || limb[0] == '3';
      const auto& arm = robot.joints[joint_index(robot, std::string("arm") + limb)];
      const auto& leg = robot.joints[joint_index(robot, std::string("leg") + limb)];
      const auto& ext = robot.joints[joint_index(robot, std::string("ext") + limb)];
      CHECK(arm.anchor[1] == Approx(right ? -0.086 : 0.086));
      CHECK(arm.anchor[0] == Approx(front ? 0.145 : -0.145));
      CHECK(arm.axis[2] == (right ? 1.0 : -1.0));  // a positive angle swings the limb forward
      CHECK(leg.axis[0] == -1.0);
      CHECK(leg.anchor[1] == Approx(right ? -0.159 : 0.159));
      CHECK(arm.cyclic);
      CHECK(leg.cyclic);
      CHECK(ext.held);
      CHECK(ext.servo.max_effort == 50.0);
      CHECK(arm.servo.gain == 20.0);
      CHECK(arm.servo.max_effort == 2.5);
      CHECK(arm.servo.max_speed == Approx(2 * std::acos(-1.0)));
      const auto& foot = robot.bodies[body_index(robot, std::string("foot") + limb)];
      CHECK(foot.pose.position[1] == Approx(right ? -0.177 : 0.177));
      CHECK(foot.pose.position[2] - foot.size[2] / 2 == Approx(0.0005).margin(1e-12));
    }
    const auto& head = robot.bodies[robot.tracked_point.body];
    CHECK(head.name == "head");
    CHECK(head.mass == 0.0031);
    CHECK(head.pose.position[0] == Approx(0.160));
    CHECK(robot.controlled.size() == 8);
    CHECK(robot.joints[robot.controlled[0].joint].name == "arm0");
    CHECK(robot.joints[robot.controlled[7].joint].name == "leg4");
  }
}
