// Unit tests of physics.simbody beyond the shared conformance suite: parameter checking and
// model options that must not change the physics.
#include <catch2/catch.hpp>
#include <cmath>

#include <nlohmann/json.hpp>

#include "morphodev/errors.hpp"
#include "morphodev/io/json_schema.hpp"
#include "robot_fixtures.hpp"
#include "simbody_backend.hpp"
#include "simbody_parameters.hpp"

using morphodev::Observation;
using morphodev::PhysicsSettings;
using morphodev::RobotInstance;
using morphodev::simbody::SimbodyBackend;

namespace {

// Runs the quadruped for `control_steps` 100 ms control steps of a sine gait.
Observation gait(const nlohmann::json& params, int control_steps) {
  const SimbodyBackend backend(params);
  const RobotInstance robot = morphodev::conformance::quadruped(0.0375);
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

// The pointer of the first problem the registry's check (the plugin's schema) finds.
std::string pointer_of(const nlohmann::json& params) {
  const nlohmann::json schema = nlohmann::json::parse(morphodev::simbody::kParametersSchema);
  const auto problems = morphodev::validate_json(params, schema, "", "");
  return problems.empty() ? "(accepted)" : problems.at(0).pointer;
}

}  // namespace

TEST_CASE(
    "simbody parameters: the field list reads every schema property, defaults from the schema",
    "[simbody][parameters]") {
  const nlohmann::json schema = nlohmann::json::parse(morphodev::simbody::kParametersSchema);
  CHECK(schema.at("additionalProperties") == false);
  nlohmann::json defaults = nlohmann::json::object();
  for (const auto& item : schema.at("properties").items()) {
    REQUIRE(item.value().contains("default"));
    defaults[item.key()] = item.value().at("default");
  }
  // parse_parameters({}) takes every value from the schema: each field reads back as its default.
  auto p = morphodev::simbody::parse_parameters(nlohmann::json::object());
  size_t listed = 0;
  morphodev::simbody::for_each_field(p, [&](const char* key, auto& field) {
    INFO(key);
    REQUIRE(defaults.contains(key));
    CHECK(nlohmann::json(field) == defaults.at(key));
    ++listed;
  });
  CHECK(listed == defaults.size());  // every key has its field
}

TEST_CASE("simbody parameters: every enum name of the schema reads as its own value",
          "[simbody][parameters]") {
  const nlohmann::json schema = nlohmann::json::parse(morphodev::simbody::kParametersSchema);
  for (const char* key : {"integrator", "contact_model", "contact_spheres"}) {
    for (const nlohmann::json& name : schema.at("properties").at(key).at("enum")) {
      INFO(key << " = " << name);
      auto p = morphodev::simbody::parse_parameters({{key, name}});
      morphodev::simbody::for_each_field(p, [&](const char* field_key, auto& field) {
        if (std::string(field_key) == key) CHECK(nlohmann::json(field) == name);
      });
    }
  }
  CHECK(morphodev::simbody::parse_parameters({{"substeps", 4}}).substeps == 4);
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
  const RobotInstance robot = morphodev::conformance::quadruped(0.0);
  auto sim = backend.create(robot, PhysicsSettings{});
  sim->set_targets(std::vector<double>(robot.controlled.size(), 0.0));
  for (int i = 0; i < 400; ++i) sim->step();
  CHECK(o.sane);
  CHECK(sim->observe().sane);
  CHECK(sim->observe().bodies[0].pose.position[2] == Approx(0.100).margin(0.005));
}

TEST_CASE("a wrong number of targets is refused", "[simbody][targets]") {
  const SimbodyBackend backend(nlohmann::json::object());
  auto sim = backend.create(morphodev::conformance::quadruped(0.0), PhysicsSettings{});
  CHECK_THROWS_AS(sim->set_targets({0.0, 0.0}), std::invalid_argument);
}
