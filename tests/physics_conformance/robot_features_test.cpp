// The physics contract for the robot format's newer features: the study's servo law, custom
// inertia, cyclic joints, servo-held prismatic joints and self-collision. Each case prints its
// figure ([measure]) and asserts it with the tolerance stated next to it.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include "conformance_context.hpp"
#include "robot_fixtures.hpp"

using namespace morphodev;
using namespace morphodev::conformance;

namespace {

constexpr int kStepsPerSecond = 200;  // the default 5 ms step
constexpr double kTwoPi = 2.0 * kPi;

void measure(const char* what, double value) {
  std::printf("[measure] %s %s = %.6g\n", plugin_name().c_str(), what, value);
}

// The hinged arm of robot_fixtures.hpp made light (0.25 kg) and cyclic.
RobotInstance cyclic_arm(ServoInstance servo) {
  RobotInstance r = hinged_arm({0, 0, 1}, -HUGE_VAL, HUGE_VAL, servo);
  r.bodies[1].mass = 0.25;
  r.joints[0].cyclic = true;
  r.controlled[0].lower = -kPi / 2;
  r.controlled[0].upper = kPi / 2;
  return r;
}

// Time for the servo law to close an error e0 to `tolerance`, stepped every dt: the speed
// gain * error capped at max_speed is held for one step.
double servo_law_time(double e0, double gain, double max_speed, double tolerance, double dt) {
  double e = e0;
  int steps = 0;
  while (e > tolerance && steps < 100000) {
    e -= std::min(gain * e, max_speed) * dt;
    ++steps;
  }
  return steps * dt;
}

}  // namespace

TEST_CASE("the study's servo law: a 90 degree step takes the time 20/s and 2 pi rad/s predict",
          "[physics][servo][study]") {
  const double gain = 20.0, max_speed = kTwoPi, tolerance = kPi / 180;  // to within 1 degree
  auto sim = simulate(cyclic_arm({gain, 2.5, max_speed}));
  sim->set_targets({kPi / 2});
  double at_control_step = 0.0;
  int reached = -1;
  for (int i = 1; i <= kStepsPerSecond && reached < 0; ++i) {
    const Observation& o = run_steps(*sim, 1);
    REQUIRE(o.sane);
    if (i == 20) at_control_step = o.joint_positions[0];
    if (std::abs(kPi / 2 - o.joint_positions[0]) < tolerance) reached = i;
  }
  REQUIRE(reached > 0);
  const double t = reached / double(kStepsPerSecond);
  const double predicted = servo_law_time(kPi / 2, gain, max_speed, tolerance, 0.005);
  measure("90 deg step: time to 1 deg [s]", t);
  measure("90 deg step: servo law's time [s]", predicted);
  measure("90 deg step: angle after one 100 ms control step [deg]", at_control_step * 180 / kPi);
  CHECK(t == Approx(predicted).epsilon(0.10));                   // +-10 %
  CHECK(at_control_step == Approx(max_speed * 0.1).epsilon(0.05));  // 36 degrees, +-5 %
}

TEST_CASE("a body's own inertia sets its angular acceleration", "[physics][inertia]") {
  // A torque-limited servo (0.05 N m, far target) turns the arm about the vertical axis:
  // q(t) = tau t^2 / (2 (Izz + m d^2)); the arm's centre is d = 0.1 m from the axis.
  const double tau = 0.05, m = 0.25, d = 0.1, t = 0.2;
  for (const double izz : {1e-4, 5e-3}) {
    RobotInstance r = cyclic_arm({1000.0, tau, 1000.0});
    r.bodies[1].inertia = InertiaTensor{3e-3, 3e-3, izz, 1e-5, 0.0, 0.0};
    auto sim = simulate(r);
    sim->set_targets({3.0});
    const Observation& o = run_steps(*sim, static_cast<int>(t * kStepsPerSecond));
    REQUIRE(o.sane);
    const double predicted = tau * t * t / (2.0 * (izz + m * d * d));
    measure(izz < 1e-3 ? "inertia 1e-4: q(0.2 s) / predicted" : "inertia 5e-3: q(0.2 s) / predicted",
            o.joint_positions[0] / predicted);
    CHECK(o.joint_positions[0] == Approx(predicted).epsilon(0.05));  // +-5 %
  }
}

TEST_CASE("a cyclic joint turns past 180 degrees and takes the shorter way to its target",
          "[physics][cyclic]") {
  auto sim = simulate(cyclic_arm({20.0, 2.5, kTwoPi}));
  sim->set_targets({3.0});
  REQUIRE(run_steps(*sim, kStepsPerSecond).sane);
  // -3.0 rad is 0.28 rad further on through +180 degrees, 6 rad back the other way.
  sim->set_targets({-3.0});
  const Observation& o = run_steps(*sim, kStepsPerSecond);
  REQUIRE(o.sane);
  const double expected = kTwoPi - 3.0;
  measure("cyclic: position after passing 180 deg [rad]", o.joint_positions[0]);
  CHECK(o.joint_positions[0] == Approx(expected).margin(0.01));  // continuous, not wrapped
  // The arm points where -3.0 rad (= 3.283 rad) puts it: centre 0.1 m from the anchor.
  const Vec3& p = o.bodies[1].pose.position;
  CHECK(p[0] == Approx(0.1 * std::cos(-3.0)).margin(0.002));
  CHECK(p[1] == Approx(0.1 * std::sin(-3.0)).margin(0.002));
}

TEST_CASE("a held leg extension sags under the body's weight by what its servo predicts",
          "[physics][held]") {
  const RobotInstance robot = quadruped_robot(0.075);
  std::vector<int> held;
  double feet = 0.0, total = 0.0;
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    if (robot.joints[j].held) {
      held.push_back(static_cast<int>(j));
      feet += robot.bodies[static_cast<size_t>(robot.joints[j].child)].mass;
    }
  }
  for (const BodyInstance& b : robot.bodies) total += b.mass;
  if (held.empty()) SUCCEED("the quadruped has no held joints");
  if (held.empty()) return;
  auto sim = simulate(robot);
  sim->set_targets(std::vector<double>(robot.controlled.size(), 0.0));
  const Observation& o = run_steps(*sim, 2 * kStepsPerSecond);
  REQUIRE(o.sane);
  double sag = 0.0;
  for (const int j : held) sag -= o.joint_positions[static_cast<size_t>(j)] / held.size();
  // Each held joint carries everything but the feet: F = (M - m_feet) g / 4 for four legs.
  const double load = (total - feet) * 9.81 / static_cast<double>(held.size());
  const ServoInstance& servo = robot.joints[static_cast<size_t>(held[0])].servo;
  const double predicted = predicted_held_sag(load, servo);
  measure("held extension: load per joint [N]", load);
  measure("held extension: mean sag [m]", sag);
  measure("held extension: predicted sag [m]", predicted);
  CHECK(load < servo.max_effort);  // the servo holds (50 N)
  // At least what the servo law predicts (-2 um); an iterative solver that stops before it
  // converges adds some (physics.ode at its default 20 QuickStep iterations: 0.22 mm), but the
  // joint must hold: at most 0.5 mm more.
  CHECK(sag >= predicted - 2e-6);
  CHECK(sag <= predicted + 5e-4);
}

TEST_CASE("a leg swung inward stops on the body instead of passing through it",
          "[physics][self_collision]") {
  // Weightless, floating: the left front leg (positive angle = inward) is driven to 115
  // degrees; the torso is in the way at about 94 degrees (the foot tip reaches the torso's
  // underside). Without self-collision the same command reaches 115 degrees.
  RobotInstance robot = quadruped_robot(0.075);
  if (!robot.self_collision) SUCCEED("the quadruped has self-collision off");
  if (!robot.self_collision) return;
  for (BodyInstance& b : robot.bodies) b.pose.position[2] += 0.5;
  for (JointInstance& j : robot.joints) j.anchor[2] += 0.5;
  size_t leg = 0;
  for (size_t c = 0; c < robot.controlled.size(); ++c) {
    if (robot.joints[static_cast<size_t>(robot.controlled[c].joint)].name == "leg3") leg = c;
  }
  PhysicsSettings weightless;
  weightless.gravity = 0.0;
  const double target = 2.0;
  auto final_angle = [&](bool self_collision) {
    RobotInstance r = robot;
    r.self_collision = self_collision;
    auto sim = simulate(r, nlohmann::json::object(), weightless);
    std::vector<double> targets(r.controlled.size(), 0.0);
    targets[leg] = target;
    sim->set_targets(targets);
    const Observation& o = run_steps(*sim, kStepsPerSecond);
    REQUIRE(o.sane);
    return o.joint_positions[static_cast<size_t>(r.controlled[leg].joint)];
  };
  const double stopped = final_angle(true);
  const double free = final_angle(false);
  measure("leg swung inward: stop angle with self-collision [deg]", stopped * 180 / kPi);
  measure("leg swung inward: angle without self-collision [deg]", free * 180 / kPi);
  CHECK(free == Approx(target).margin(0.02));
  CHECK(stopped * 180 / kPi == Approx(94.0).margin(4.0));  // the geometry's 94 deg, +-4 deg
}
