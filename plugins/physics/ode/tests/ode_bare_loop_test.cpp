#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "morphodev/robot_model.hpp"
#include "ode_bare_loop.hpp"
#include "ode_parameters.hpp"
#include "ode_runtime.hpp"
#include "ode_simulation.hpp"

using namespace morphodev;

namespace {

/// Targets sweeping each controlled joint's range, different per joint and control step.
std::vector<std::vector<double>> sweep(const RobotInstance& robot, int control_steps) {
  std::vector<std::vector<double>> rows;
  for (int k = 0; k < control_steps; ++k) {
    std::vector<double> row;
    for (size_t j = 0; j < robot.controlled.size(); ++j) {
      const TargetRange& r = robot.controlled[j];
      const double s = 0.5 + 0.5 * std::sin(0.7 * k + 1.3 * static_cast<double>(j));
      row.push_back(r.lower + s * (r.upper - r.lower));
    }
    rows.push_back(row);
  }
  return rows;
}

/// The plugin's final position of body 0 for the same run.
Vec3 plugin_evaluation(const RobotInstance& robot, const ode::OdeParameters& p,
                       const ReferenceRun& run) {
  ode::OdeSimulation sim(robot, run.settings, p);
  sim.set_targets(std::vector<double>(robot.controlled.size(), 0.0));
  for (int s = 0; s < run.warmup_steps; ++s) sim.step();
  for (const auto& row : run.targets) {
    sim.set_targets(row);
    for (int s = 0; s < run.steps_per_control; ++s) sim.step();
  }
  const Observation& o = sim.observe();
  REQUIRE(o.sane);
  return o.bodies.at(0).pose.position;
}

}  // namespace

TEST_CASE("ode bare loop: reproduces the plugin's trajectory bit for bit", "[ode]") {
  ode::prepare_thread();
  struct Case {
    std::string robot_file;
    nlohmann::json params;
    int warmup_steps;
  };
  const std::string robots = MORPHODEV_SOURCE_DIR "/experiments/robots/";
  const std::vector<Case> cases = {
      // The study's robot (held prismatic feet, cylinder head, own inertias, cyclic joints,
      // self-collision) with the study's solver settings and warm-up.
      {robots + "quadruped_8dof.json",
       {{"solver_iterations", 100},
        {"erp", 0.6},
        {"cfm", 1e-5},
        {"contact_cfm", 0.0},
        {"max_contacts", 64}},
       10},
      // The first quadruped (revolute joints with limits, boxes) at the plugin's defaults.
      {robots + "quadruped_8dof_v0.json", nlohmann::json::object(), 0},
      {robots + "quadruped_8dof_v0.json", {{"merge_locked_joints", false}}, 3},
  };
  for (const Case& c : cases) {
    INFO(c.robot_file << " " << c.params.dump());
    const RobotInstance robot = RobotModel::load(c.robot_file).resolve({});
    const ode::OdeParameters p = ode::parse_parameters(c.params);
    ReferenceRun run;
    run.warmup_steps = c.warmup_steps;
    run.steps_per_control = 20;
    run.targets = sweep(robot, 12);
    const Vec3 engine = plugin_evaluation(robot, p, run);
    const Vec3 bare = ode::bare_evaluation(robot, p, run);
    CHECK(std::abs(engine[0]) > 1e-6);  // the robot moved: a real comparison
    for (size_t k = 0; k < 3; ++k) CHECK(bare[k] == engine[k]);
  }
}
