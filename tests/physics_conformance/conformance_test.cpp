// The physics contract every backend must meet. Each case asserts a number with the tolerance
// stated next to it; fixtures are built in robot_fixtures.hpp.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

#include "conformance_context.hpp"
#include "robot_fixtures.hpp"

using namespace morphodev;
using namespace morphodev::conformance;

namespace {

constexpr double kG = 9.81;
constexpr int kStepsPerSecond = 200;  // the default 5 ms step

double horizontal_distance(const Vec3& a, const Vec3& b) {
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}

void measure(const char* what, double value) {
  std::printf("[measure] %s %s = %.6g\n", plugin_name().c_str(), what, value);
}

// Height of the torso centre above the lowest point of the robot at its start pose: where a
// robot standing on its feet at the start pose settles.
double standing_height(const RobotInstance& robot) {
  double lowest = robot.bodies[0].pose.position[2];
  for (const BodyInstance& b : robot.bodies) {
    lowest = std::min(lowest, b.pose.position[2] - b.size[2] / 2.0);  // axis-aligned boxes
  }
  return robot.bodies[0].pose.position[2] - lowest;
}

// Torso position after standing with all targets 0 for `seconds`.
Vec3 standing_torso(double extension, double seconds) {
  const RobotInstance robot = quadruped_robot(extension);
  auto sim = simulate(robot);
  sim->set_targets(std::vector<double>(robot.controlled.size(), 0.0));
  const Observation& o = run_steps(*sim, static_cast<int>(seconds * kStepsPerSecond));
  REQUIRE(o.sane);
  return o.bodies[0].pose.position;
}

// A controlled hinge about `axis` driven to `target`; returns the joint position per step.
std::vector<double> hinge_response(Vec3 axis, double target, ServoInstance servo, int steps,
                                   double lower = -1.5, double upper = 1.5) {
  auto sim = simulate(hinged_arm(axis, lower, upper, servo));
  sim->set_targets({target});
  std::vector<double> positions;
  for (int i = 0; i < steps; ++i) {
    sim->step();
    const Observation& o = sim->observe();
    REQUIRE(o.sane);
    positions.push_back(o.joint_positions[0]);
  }
  return positions;
}

// Observations of the quadruped driven by a fixed sine pattern, one per 20 steps.
std::vector<Observation> driven_quadruped(int control_steps) {
  const RobotInstance robot = quadruped_robot(0.0375);
  auto sim = simulate(robot);
  std::vector<Observation> trace;
  std::vector<double> targets(robot.controlled.size());
  for (int k = 0; k < control_steps; ++k) {
    for (size_t j = 0; j < targets.size(); ++j) {
      const TargetRange& r = robot.controlled[j];
      const double u = 0.5 + 0.5 * std::sin(1.0 * k + 0.7 * static_cast<double>(j));
      targets[j] = r.lower + u * (r.upper - r.lower);
    }
    sim->set_targets(targets);
    trace.push_back(run_steps(*sim, 20));
  }
  return trace;
}

bool identical(const Observation& a, const Observation& b) {
  if (a.time != b.time || a.sane != b.sane || a.bodies.size() != b.bodies.size() ||
      a.joint_positions != b.joint_positions) {
    return false;
  }
  for (size_t i = 0; i < a.bodies.size(); ++i) {
    const BodyState& x = a.bodies[i];
    const BodyState& y = b.bodies[i];
    if (x.pose.position != y.pose.position || x.pose.orientation != y.pose.orientation ||
        x.linear_velocity != y.linear_velocity || x.angular_velocity != y.angular_velocity) {
      return false;
    }
  }
  return true;
}

}  // namespace

TEST_CASE("dropped quadruped settles at the height its geometry predicts and stays put",
          "[physics][settle]") {
  INFO("quadruped from the " << quadruped_source());
  const RobotInstance robot = quadruped_robot(0.0);
  auto sim = simulate(robot);
  sim->set_targets(std::vector<double>(robot.controlled.size(), 0.0));
  const Vec3 settled = run_steps(*sim, 2 * kStepsPerSecond).bodies[0].pose.position;
  const Observation& later = run_steps(*sim, 3 * kStepsPerSecond);
  REQUIRE(later.sane);
  const double drift = horizontal_distance(later.bodies[0].pose.position, settled);
  const double predicted = standing_height(robot);
  measure("settle height error [m]", settled[2] - predicted);
  measure("drift over 3 s [m]", drift);
  CHECK(settled[2] == Approx(predicted).margin(0.005));  // +-5 mm
  CHECK(drift < 0.001);                              // < 1 mm in 3 s
}

TEST_CASE("leg_extension raises the standing body by the extension", "[physics][settle]") {
  const double e = 0.075;
  const double z0 = standing_torso(0.0, 2.0)[2];
  const double ze = standing_torso(e, 2.0)[2];
  measure("raise error for e=0.075 [m]", (ze - z0) - e);
  CHECK(ze - z0 == Approx(e).margin(0.002));  // +-2 mm
}

TEST_CASE("servo step response follows the gain and the speed limit", "[physics][servo]") {
  // Vertical axis: no gravity load, ample torque. Bang at max_speed until the error is
  // max_speed/gain, then exponential decay with time constant 1/gain.
  const double gain = 20.0, max_speed = 5.0, target = 1.0, tolerance = 0.01;
  const std::vector<double> q = hinge_response({0, 0, 1}, target, {gain, 50.0, max_speed}, 200);
  const double bang_end = (target - max_speed / gain) / max_speed;
  const double predicted = bang_end + std::log((max_speed / gain) / tolerance) / gain;
  int reached = -1;
  for (size_t i = 0; i < q.size() && reached < 0; ++i) {
    if (std::abs(target - q[i]) < tolerance) reached = static_cast<int>(i) + 1;
  }
  REQUIRE(reached > 0);
  const double t_reached = reached / static_cast<double>(kStepsPerSecond);
  measure("servo time to 0.01 rad [s]", t_reached);
  measure("servo predicted time [s]", predicted);
  CHECK(q[19] == Approx(max_speed * 0.1).epsilon(0.05));  // at 0.1 s: max_speed * t, +-5 %
  CHECK(t_reached == Approx(predicted).epsilon(0.15));    // +-15 %
  CHECK(q.back() == Approx(target).margin(0.005));        // settles on the target
}

TEST_CASE("a servo cannot exceed its max_effort", "[physics][servo]") {
  // Horizontal axis (0,-1,0): positive targets lift the 1 kg arm whose centre is 0.1 m out,
  // a gravity torque of 0.981 N m.
  const double load = 1.0 * kG * 0.1;
  const std::vector<double> weak = hinge_response({0, -1, 0}, 0.5, {20.0, 0.5 * load, 5.0}, 200);
  const std::vector<double> strong = hinge_response({0, -1, 0}, 0.5, {20.0, 2.0 * load, 5.0}, 200);
  measure("weak servo final position [rad]", weak.back());
  measure("strong servo final position [rad]", strong.back());
  CHECK(weak.back() < 0.0);                          // sags below the start pose
  CHECK(strong.back() == Approx(0.5).margin(0.02));  // lifts to the target, +-0.02 rad
}

TEST_CASE("joint positions follow the right-hand rule about the joint axis", "[physics][servo]") {
  auto sim = simulate(hinged_arm({0, 0, 1}, -1.5, 1.5, {20.0, 50.0, 5.0}));
  sim->set_targets({0.6});
  const Observation& o = run_steps(*sim, 100);
  const Vec3& arm = o.bodies[1].pose.position;
  CHECK(o.joint_positions[0] == Approx(0.6).margin(0.005));
  CHECK(std::atan2(arm[1], arm[0]) == Approx(o.joint_positions[0]).margin(0.002));
}

TEST_CASE("prismatic positions grow along the joint axis", "[physics][servo]") {
  auto sim = simulate(slider_block(-0.1, 0.1, {20.0, 20.0, 1.0}));
  sim->set_targets({0.05});
  const Observation& o = run_steps(*sim, 100);
  CHECK(o.joint_positions[0] == Approx(0.05).margin(0.001));
  CHECK(o.bodies[1].pose.position[0] == Approx(o.joint_positions[0]).margin(0.001));
}

TEST_CASE("joint limits hold against targets beyond them", "[physics][limits]") {
  const ServoInstance servo{20.0, 50.0, 5.0};
  const double up = hinge_response({0, 0, 1}, 1.2, servo, 200, -0.6, 0.4).back();
  const double down = hinge_response({0, 0, 1}, -1.2, servo, 200, -0.6, 0.4).back();
  auto slider = simulate(slider_block(-0.05, 0.03, {20.0, 20.0, 1.0}));
  slider->set_targets({0.1});
  const double slide = run_steps(*slider, 200).joint_positions[0];
  measure("hinge overshoot past upper limit [rad]", up - 0.4);
  CHECK(up == Approx(0.4).margin(0.02));       // +-0.02 rad
  CHECK(down == Approx(-0.6).margin(0.02));    // +-0.02 rad
  CHECK(slide == Approx(0.03).margin(0.002));  // +-2 mm
}

TEST_CASE("a sliding block decelerates at mu g and stops after v0^2 / (2 mu g)",
          "[physics][friction]") {
  const double mu = 0.5, v0 = 2.0;
  auto sim = simulate(sliding_box({v0, 0, 0}), {{"friction", mu}});
  const Observation& early = run_steps(*sim, 10);  // t = 0.05 s
  const double v_early = early.bodies[0].linear_velocity[0];
  const double x_start = 0.0;
  const Observation& late = run_steps(*sim, 50);  // t = 0.30 s, still sliding
  const double deceleration = (v_early - late.bodies[0].linear_velocity[0]) / 0.25;
  const Observation& end = run_steps(*sim, 140);  // t = 1 s, long stopped
  REQUIRE(end.sane);
  const double distance = end.bodies[0].pose.position[0] - x_start;
  measure("deceleration / (mu g)", deceleration / (mu * kG));
  measure("stop distance / (v0^2 / 2 mu g)", distance / (v0 * v0 / (2 * mu * kG)));
  CHECK(deceleration == Approx(mu * kG).epsilon(0.10));              // +-10 %
  CHECK(distance == Approx(v0 * v0 / (2 * mu * kG)).epsilon(0.10));  // +-10 %
  CHECK(std::abs(end.bodies[0].linear_velocity[0]) < 0.01);          // stopped
}

TEST_CASE("identical inputs give bit-identical observations, also on parallel threads",
          "[physics][determinism]") {
  const std::vector<Observation> reference = driven_quadruped(30);
  std::vector<Observation> a, b;
  std::thread ta([&] { a = driven_quadruped(30); });
  std::thread tb([&] { b = driven_quadruped(30); });
  ta.join();
  tb.join();
  REQUIRE(reference.size() == 30);
  REQUIRE(a.size() == reference.size());
  REQUIRE(b.size() == reference.size());
  int mismatches = 0;
  for (size_t k = 0; k < reference.size(); ++k) {
    mismatches += identical(reference[k], a[k]) ? 0 : 1;
    mismatches += identical(reference[k], b[k]) ? 0 : 1;
  }
  CHECK(mismatches == 0);
  CHECK(reference.back().sane);
}

TEST_CASE("the observation is complete and time advances by the step", "[physics][observe]") {
  const RobotInstance robot = quadruped_robot(0.05);
  auto sim = simulate(robot);
  const Observation& start = sim->observe();
  REQUIRE(start.bodies.size() == robot.bodies.size());
  REQUIRE(start.joint_positions.size() == robot.joints.size());
  CHECK(start.time == 0.0);
  CHECK(start.sane);
  double pose_error = 0.0;
  for (size_t i = 0; i < robot.bodies.size(); ++i) {
    for (size_t k = 0; k < 3; ++k) {
      pose_error = std::max(pose_error, std::abs(start.bodies[i].pose.position[k] -
                                                 robot.bodies[i].pose.position[k]));
    }
  }
  CHECK(pose_error < 1e-9);  // every original body at its start pose
  sim->set_targets(std::vector<double>(robot.controlled.size(), 0.3));
  for (int n = 1; n <= 50; ++n) {
    sim->step();
    const Observation& o = sim->observe();
    REQUIRE(o.bodies.size() == robot.bodies.size());
    REQUIRE(o.joint_positions.size() == robot.joints.size());
    REQUIRE(o.time == Approx(n * 0.005).margin(1e-12));
  }
  const Observation& o = sim->observe();
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    if (robot.joints[j].locked) CHECK(std::abs(o.joint_positions[j]) < 1e-6);
  }
  for (const BodyState& s : o.bodies) {
    const Quaternion& q = s.pose.orientation;
    CHECK(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] == Approx(1.0).margin(1e-9));
  }
}

TEST_CASE("a NaN target is flagged as a blow-up and stepping on is harmless", "[physics][blowup]") {
  const RobotInstance robot = quadruped_robot(0.0);
  auto sim = simulate(robot);
  std::vector<double> targets(robot.controlled.size(), 0.0);
  targets[1] = std::nan("");
  sim->set_targets(targets);
  const Observation& o = run_steps(*sim, 100);
  CHECK_FALSE(o.sane);
  CHECK(o.time == Approx(0.5).margin(1e-12));
  sim->set_targets(std::vector<double>(robot.controlled.size(), 0.0));
  CHECK_FALSE(run_steps(*sim, 10).sane);  // stays flagged
}

TEST_CASE("absurd velocities and deep penetration are flagged as blow-ups", "[physics][blowup]") {
  auto fast = simulate(sliding_box({1e4, 0, 0}));
  CHECK_FALSE(run_steps(*fast, 2).sane);  // > 50 m/s
  RobotInstance buried = sliding_box({0, 0, 0});
  buried.bodies[0].pose.position[2] = -0.3;  // 0.35 m under the ground
  auto deep = simulate(buried);
  CHECK_FALSE(run_steps(*deep, 2).sane);
  auto calm = simulate(sliding_box({0, 0, 0}));
  CHECK(run_steps(*calm, 20).sane);  // the same box resting is fine
}

TEST_CASE("with motion_range_scale s the controlled joints stay within s * 90 degrees",
          "[physics][motion_range]") {
  // The servos' own accuracy, away from ground loads (which may push a joint as far as its
  // torque limit allows): weightless, floating 0.5 m up, controller-like targets sweeping the
  // scaled ranges (jumps of up to the whole range per control step), sampled every physics
  // step. Tolerance: 8 degrees of servo overshoot; a 2 N m servo at 15 rad/s cannot brake a limb
  // sooner (measured: physics.ode 4.2 deg, physics.simbody 5.4 deg).
  const double s = 0.5;
  RobotInstance robot = quadruped_robot(0.075, s);
  for (BodyInstance& b : robot.bodies) b.pose.position[2] += 0.5;
  for (JointInstance& j : robot.joints) j.anchor[2] += 0.5;
  PhysicsSettings weightless;
  weightless.gravity = 0.0;
  auto sim = simulate(robot, nlohmann::json::object(), weightless);
  std::vector<double> targets(robot.controlled.size());
  double worst = 0.0;
  for (int k = 0; k < 30; ++k) {
    for (size_t j = 0; j < targets.size(); ++j) {
      const TargetRange& r = robot.controlled[j];
      REQUIRE(std::max(std::abs(r.lower), std::abs(r.upper)) <= s * kPi / 2 + 1e-9);
      const double u = 0.5 + 0.5 * std::sin(1.0 * k + 0.7 * static_cast<double>(j));
      targets[j] = r.lower + u * (r.upper - r.lower);
    }
    sim->set_targets(targets);
    for (int i = 0; i < 20; ++i) {
      const Observation& o = run_steps(*sim, 1);
      REQUIRE(o.sane);
      for (const TargetRange& r : robot.controlled) {
        worst = std::max(worst, std::abs(o.joint_positions[static_cast<size_t>(r.joint)]));
      }
    }
  }
  measure("largest |joint| / (s * 90 deg)", worst / (s * kPi / 2));
  CHECK(worst <= s * kPi / 2 + 8.0 * kPi / 180);  // + 8 degrees
  CHECK(worst >= s * kPi / 2 - 8.0 * kPi / 180);  // and the range is actually used
}
