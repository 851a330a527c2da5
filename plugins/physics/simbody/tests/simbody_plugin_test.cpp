// Unit tests of physics.simbody beyond the shared conformance suite: parameter checking and
// model options that must not change the physics.
#include <catch2/catch.hpp>
#include <cmath>

#include <nlohmann/json.hpp>

#include "morphodev/errors.hpp"
#include "quadruped_fixture.hpp"
#include "simbody_backend.hpp"
#include "simbody_parameters.hpp"

using morphodev::InputError;
using morphodev::Observation;
using morphodev::PhysicsSettings;
using morphodev::RobotInstance;
using morphodev::simbody::SimbodyBackend;

namespace {

// Runs the quadruped for `control_steps` 100 ms control steps of a sine gait.
Observation gait(const nlohmann::json& params, int control_steps) {
  const SimbodyBackend backend(params);
  const RobotInstance robot = morphodev::simbody::testing::quadruped(0.0375);
  auto sim = backend.create(robot, PhysicsSettings{});
  std::vector<double> targets(robot.controlled.size());
  for (int k = 0; k < control_steps; ++k) {
    for (size_t i = 0; i < targets.size(); ++i) {
      targets[i] = 0.8 * std::sin(1.0 * k + 0.7 * static_cast<double>(i));
    }
    sim->set_targets(targets);
    for (int s = 0; s < 20; ++s) sim->step();
  }
  return sim->observe();
}

std::string pointer_of(const nlohmann::json& params) {
  try {
    const SimbodyBackend backend(params);
    (void)backend;
  } catch (const InputError& e) {
    return e.problems().at(0).pointer;
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("the schema's defaults are the typed defaults", "[simbody][parameters]") {
  const nlohmann::json schema = nlohmann::json::parse(morphodev::simbody::kParametersSchema);
  nlohmann::json defaults = nlohmann::json::object();
  for (const auto& item : schema.at("properties").items()) {
    REQUIRE(item.value().contains("default"));
    defaults[item.key()] = item.value().at("default");
  }
  CHECK(schema.at("additionalProperties") == false);
  const auto from_schema = morphodev::simbody::parse_parameters(defaults);
  const auto typed = morphodev::simbody::SimbodyParameters{};
  CHECK(from_schema.stiffness == typed.stiffness);
  CHECK(from_schema.friction == typed.friction);
  CHECK(from_schema.transition_velocity == typed.transition_velocity);
  CHECK(from_schema.servo_velocity_gain == typed.servo_velocity_gain);
  CHECK(from_schema.limit_stiffness == typed.limit_stiffness);
  CHECK(from_schema.substeps == typed.substeps);
  CHECK(from_schema.integrator == typed.integrator);
}

TEST_CASE("bad parameters are refused with the pointer of the bad value", "[simbody][parameters]") {
  CHECK(pointer_of({{"frictoin", 1.0}}) == "/frictoin");
  CHECK(pointer_of({{"friction", -1.0}}) == "/friction");
  CHECK(pointer_of({{"substeps", 0}}) == "/substeps");
  CHECK(pointer_of({{"integrator", "leapfrog"}}) == "/integrator");
  CHECK(pointer_of({{"stiffness", "hard"}}) == "/stiffness");
  CHECK(pointer_of({{"friction", 0.5}}) == "(accepted)");
}

TEST_CASE("merging locked bodies gives the same motion as Weld mobilizers", "[simbody][model]") {
  const Observation merged = gait({{"merge_locked_joints", true}}, 10);
  const Observation welded = gait({{"merge_locked_joints", false}}, 10);
  REQUIRE(merged.sane);
  REQUIRE(welded.sane);
  for (size_t b = 0; b < merged.bodies.size(); ++b) {
    for (int k = 0; k < 3; ++k) {
      CHECK(merged.bodies[b].pose.position[k] ==
            Approx(welded.bodies[b].pose.position[k]).margin(1e-6));
    }
  }
}

TEST_CASE("Simbody's SmoothSphereHalfSpaceForce contact stands the quadruped too",
          "[simbody][contact]") {
  const Observation o = gait({{"contact_model", "smooth_sphere_half_space"}}, 0);
  const SimbodyBackend backend(nlohmann::json{{"contact_model", "smooth_sphere_half_space"}});
  const RobotInstance robot = morphodev::simbody::testing::quadruped(0.0);
  auto sim = backend.create(robot, PhysicsSettings{});
  sim->set_targets(std::vector<double>(robot.controlled.size(), 0.0));
  for (int i = 0; i < 400; ++i) sim->step();
  CHECK(o.sane);
  CHECK(sim->observe().sane);
  CHECK(sim->observe().bodies[0].pose.position[2] == Approx(0.100).margin(0.005));
}

TEST_CASE("a wrong number of targets is refused", "[simbody][targets]") {
  const SimbodyBackend backend(nlohmann::json::object());
  auto sim = backend.create(morphodev::simbody::testing::quadruped(0.0), PhysicsSettings{});
  CHECK_THROWS_AS(sim->set_targets({0.0, 0.0}), std::invalid_argument);
}
