#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "mujoco_model.hpp"
#include "mujoco_parameters.hpp"
#include "mujoco_simulation.hpp"
#include "robot_fixtures.hpp"

using namespace morphodev;

namespace {

// The schema's defaults, as the registry would pass them.
nlohmann::json schema_defaults() {
  nlohmann::json defaults = nlohmann::json::object();
  const nlohmann::json schema = nlohmann::json::parse(mujoco::kParametersSchema);
  for (const auto& item : schema.at("properties").items()) {
    defaults[item.key()] = item.value().at("default");
  }
  return defaults;
}

mujoco::MujocoParameters defaults() {
  return mujoco::read_parameters(schema_defaults());
}

std::unique_ptr<mujoco::MujocoSimulation> simulate(const RobotInstance& robot,
                                                   const mujoco::MujocoParameters& p = defaults()) {
  std::shared_ptr<const mjModel> model =
      mujoco::compile_mjcf(mujoco::robot_mjcf(robot, PhysicsSettings{}, p));
  return std::make_unique<mujoco::MujocoSimulation>(robot, PhysicsSettings{}, model, p);
}

}  // namespace

TEST_CASE("mujoco parameters: every schema property has a default that is read", "[mujoco]") {
  const nlohmann::json given = schema_defaults();
  const mujoco::MujocoParameters p = mujoco::read_parameters(given);
  CHECK(p.friction == given.at("friction").get<double>());
  CHECK(p.cone == "pyramidal");
  CHECK(p.solver_iterations == given.at("solver_iterations").get<int>());
  for (const auto& item : given.items()) {
    nlohmann::json missing = given;
    missing.erase(item.key());
    CHECK_THROWS(mujoco::read_parameters(missing));  // every key is read
  }
}

TEST_CASE("mujoco model: locked joints weld, the others become hinges and slides", "[mujoco]") {
  const RobotInstance robot = conformance::quadruped(0.05);
  const mujoco::ModelPointer model =
      mujoco::compile_mjcf(mujoco::robot_mjcf(robot, PhysicsSettings{}, defaults()));
  int unlocked = 0;
  for (const JointInstance& j : robot.joints) unlocked += j.locked ? 0 : 1;
  CHECK(model->nbody == static_cast<int>(robot.bodies.size()) + 1);  // and the world
  CHECK(model->njnt == unlocked + 1);                                // and the free joint
  CHECK(model->nv == unlocked + 6);
  CHECK(model->opt.timestep == PhysicsSettings{}.step);
}

TEST_CASE("mujoco model: nested relative poses rebuild every start pose", "[mujoco]") {
  RobotInstance robot = conformance::quadruped(0.05);
  robot.bodies[3].pose.orientation = {0.8, 0.6, 0.0, 0.0};  // a rotated foot
  robot.bodies[2].pose.orientation = {0.6, 0.0, 0.8, 0.0};  // and its rotated leg
  const auto sim = simulate(robot);
  const Observation& o = sim->observe();
  double worst = 0.0;
  for (size_t b = 0; b < robot.bodies.size(); ++b) {
    for (size_t k = 0; k < 3; ++k) {
      worst = std::max(worst,
                       std::abs(o.bodies[b].pose.position[k] - robot.bodies[b].pose.position[k]));
    }
    const Quaternion& q = o.bodies[b].pose.orientation;
    const Quaternion& r = robot.bodies[b].pose.orientation;
    const double dot = q[0] * r[0] + q[1] * r[1] + q[2] * r[2] + q[3] * r[3];
    worst = std::max(worst, 1.0 - std::abs(dot));
  }
  CHECK(worst < 1e-12);
}

TEST_CASE("mujoco simulation: robots that cannot be built are refused", "[mujoco]") {
  RobotInstance loop = conformance::quadruped(0.0);
  loop.joints[1].child = loop.joints[0].child;  // a body held by two joints
  CHECK_THROWS_AS(simulate(loop), std::invalid_argument);
  RobotInstance self = conformance::quadruped(0.0);
  self.joints[0].child = 0;
  CHECK_THROWS_AS(simulate(self), std::invalid_argument);
  RobotInstance massless = conformance::quadruped(0.0);
  massless.bodies[2].mass = 0.0;  // MuJoCo's compiler refuses it
  CHECK_THROWS_AS(simulate(massless), std::invalid_argument);
  CHECK_THROWS_AS(simulate(conformance::quadruped(0.0))->set_targets({1.0}), std::invalid_argument);
}

TEST_CASE("mujoco simulation: self_collision makes robot bodies collide but excluded pairs",
          "[mujoco]") {
  RobotInstance stack = conformance::sliding_box({0, 0, 0});
  stack.bodies.push_back(conformance::box("top", {0.2, 0.2, 0.1}, 1.0, {0.0, 0.0, 0.35}));
  stack.bodies[1].collides_with_ground = false;
  const auto top_height = [&](bool self_collision, bool excluded = false) {
    stack.self_collision = self_collision;
    stack.collision_exclusions.clear();
    if (excluded) stack.collision_exclusions.push_back({0, 1});
    const auto sim = simulate(stack);
    for (int i = 0; i < 300; ++i) sim->step();
    return sim->observe().bodies[1].pose.position[2];
  };
  CHECK(top_height(true) == Approx(0.15).margin(0.005));
  CHECK(top_height(true, true) < 0.0);  // falls through the box and the ground
  CHECK(top_height(false) < 0.0);
}

TEST_CASE("mujoco model: a body keeps its own inertia, even one MuJoCo's compiler would balance",
          "[mujoco]") {
  RobotInstance robot = conformance::sliding_box({0, 0, 0});
  robot.bodies[0].inertia = InertiaTensor{5e-4, 1e-3, 1.5e-2, 0.0, 0.0, 0.0};  // A + B < C
  const mujoco::ModelPointer model =
      mujoco::compile_mjcf(mujoco::robot_mjcf(robot, PhysicsSettings{}, defaults()));
  std::vector<double> moments(model->body_inertia + 3, model->body_inertia + 6);
  std::sort(moments.begin(), moments.end());
  CHECK(moments[0] == Approx(5e-4));
  CHECK(moments[1] == Approx(1e-3));
  CHECK(moments[2] == Approx(1.5e-2));
}

TEST_CASE("mujoco model cache: one compiled model per robot text, shared", "[mujoco]") {
  mujoco::ModelCache cache;
  const std::string a =
      mujoco::robot_mjcf(conformance::quadruped(0.0), PhysicsSettings{}, defaults());
  const std::string b =
      mujoco::robot_mjcf(conformance::quadruped(0.05), PhysicsSettings{}, defaults());
  const auto first = cache.get(a);
  CHECK(cache.get(a) == first);
  CHECK(cache.get(b) != first);
  CHECK(cache.get(b)->nbody == first->nbody);
}
