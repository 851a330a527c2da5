// fitness.forward_distance on synthetic observations, loaded through the registry.

#include <cmath>

#include <catch2/catch.hpp>

#include "../forward_distance_parameters.hpp"
#include "morphodev/fitness.hpp"
#include "morphodev/plugin_registry.hpp"
#include "plugin_test_support.hpp"

namespace {

using morphodev::FitnessFunction;
using morphodev::InputError;
using morphodev::Observation;
using morphodev::PluginKind;
using morphodev::PluginRegistry;
using morphodev::Vec3;

constexpr const char* kName = "fitness.forward_distance";

const PluginRegistry& registry() {
  return morphodev::testing::build_plugins();
}

nlohmann::json resolve(const nlohmann::json& params) {
  return morphodev::testing::resolve(PluginKind::kFitness, kName, params);
}

std::shared_ptr<FitnessFunction> make(const nlohmann::json& params) {
  return morphodev::testing::make<FitnessFunction>(kName, params);
}

/// Two bodies; the fitness tracks a point 0.15 m ahead of body 1's centre.
morphodev::RobotInstance robot() {
  morphodev::RobotInstance r;
  r.bodies.resize(2);
  r.tracked_point.body = 1;
  r.tracked_point.offset = {0.15, 0.0, 0.0};
  return r;
}

/// An observation with body 1 at `position`, rotated by `yaw` about world z.
Observation at(const Vec3& position, double yaw = 0.0) {
  Observation o;
  o.bodies.resize(2);
  o.bodies[0].pose.position = {-5.0, -5.0, 0.0};  // an untracked body far away
  o.bodies[1].pose.position = position;
  o.bodies[1].pose.orientation = {std::cos(yaw / 2), 0.0, 0.0, std::sin(yaw / 2)};
  return o;
}

const Vec3 kStart{1.0, 0.5, 0.1};

}  // namespace

TEST_CASE("fitness.forward_distance is found as a fitness plugin") {
  const morphodev::PluginInfo* info = registry().find(kName);
  REQUIRE(info != nullptr);
  CHECK(info->kind == PluginKind::kFitness);
}

TEST_CASE("fitness.forward_distance defaults to displacement along +x") {
  const nlohmann::json resolved = resolve(nlohmann::json::object());
  CHECK(resolved.at("mode") == "displacement");
  CHECK(resolved.at("axis") == nlohmann::json::array({1.0, 0.0, 0.0}));
}

TEST_CASE("fitness.forward_distance is the signed displacement since the first observation") {
  const auto f = make(nlohmann::json::object());
  f->reset(robot(), at(kStart));
  CHECK(f->value() == Approx(0.0).margin(1e-12));
  const double dx = 0.3;
  f->observe(at({kStart[0] + 0.1, kStart[1] + 0.2, kStart[2]}));
  f->observe(at({kStart[0] + dx, kStart[1] - 0.4, kStart[2] + 0.05}));
  CHECK(f->value() == Approx(dx));
}

TEST_CASE("fitness.forward_distance reports the last observation, not the best one") {
  const auto f = make(nlohmann::json::object());
  f->reset(robot(), at(kStart));
  f->observe(at({kStart[0] + 0.5, kStart[1], kStart[2]}));
  f->observe(at({kStart[0] - 0.2, kStart[1], kStart[2]}));
  CHECK(f->value() == Approx(-0.2));
}

TEST_CASE("fitness.forward_distance final_coordinate includes the point's start offset") {
  const auto f = make({{"mode", "final_coordinate"}});
  f->reset(robot(), at(kStart));
  CHECK(f->value() == Approx(kStart[0] + 0.15));
  const double dx = 0.3;
  f->observe(at({kStart[0] + dx, kStart[1], kStart[2]}));
  CHECK(f->value() == Approx(kStart[0] + dx + 0.15));
}

TEST_CASE("fitness.forward_distance tracks an offset point on a rotated body") {
  const auto f = make({{"mode", "final_coordinate"}});
  f->reset(robot(), at(kStart));
  // A quarter turn about z carries the 0.15 m forward offset onto +y.
  const double yaw = std::acos(-1.0) / 2;
  f->observe(at(kStart, yaw));
  CHECK(f->value() == Approx(kStart[0]));
  const auto g = make({{"axis", {0.0, 1.0, 0.0}}});
  g->reset(robot(), at(kStart));
  g->observe(at(kStart, yaw));
  CHECK(g->value() == Approx(0.15));
}

TEST_CASE("fitness.forward_distance is negative against the axis and along a negative axis") {
  const double dx = 0.25;
  const auto plus = make(nlohmann::json::object());
  plus->reset(robot(), at(kStart));
  plus->observe(at({kStart[0] - dx, kStart[1], kStart[2]}));
  CHECK(plus->value() == Approx(-dx));
  const auto minus = make({{"axis", {-1.0, 0.0, 0.0}}});
  minus->reset(robot(), at(kStart));
  minus->observe(at({kStart[0] - dx, kStart[1], kStart[2]}));
  CHECK(minus->value() == Approx(dx));
}

TEST_CASE("fitness.forward_distance normalises the axis") {
  const double dx = 0.3;
  const double dy = 0.1;
  const auto f = make({{"axis", {2.0, 2.0, 0.0}}});
  f->reset(robot(), at(kStart));
  f->observe(at({kStart[0] + dx, kStart[1] + dy, kStart[2]}));
  CHECK(f->value() == Approx((dx + dy) / std::sqrt(2.0)));
}

TEST_CASE("fitness.forward_distance ignores observations that are not sane") {
  const auto f = make(nlohmann::json::object());
  f->reset(robot(), at(kStart));
  f->observe(at({kStart[0] + 0.2, kStart[1], kStart[2]}));
  Observation broken = at({kStart[0] + 100.0, kStart[1], kStart[2]});
  broken.sane = false;
  f->observe(broken);
  CHECK(f->value() == Approx(0.2));
}

TEST_CASE("fitness.forward_distance refuses a zero axis when created") {
  CHECK_THROWS_WITH(make({{"axis", {0.0, 0.0, 0.0}}}), Catch::Contains("/axis"));
}

TEST_CASE("fitness.forward_distance refuses a tracked body missing from the observation") {
  const auto f = make(nlohmann::json::object());
  morphodev::RobotInstance r = robot();
  r.tracked_point.body = 5;
  CHECK_THROWS_AS(f->reset(r, at(kStart)), std::invalid_argument);
}

TEST_CASE("fitness.forward_distance rejects an unknown key and an unknown mode with pointers") {
  const auto pointer_of = [](const nlohmann::json& params) {
    try {
      resolve(params);
    } catch (const InputError& e) {
      return e.problems().at(0).pointer + " " + e.problems().at(0).message;
    }
    return std::string("accepted");
  };
  CHECK_THAT(pointer_of({{"axes", {1, 0, 0}}}),
             Catch::StartsWith("/fitness/params") && Catch::Contains("axes"));
  CHECK_THAT(pointer_of({{"mode", "furthest"}}), Catch::StartsWith("/fitness/params/mode"));
  CHECK_THAT(pointer_of({{"axis", {1, 0}}}), Catch::StartsWith("/fitness/params/axis"));
}

TEST_CASE(
    "fitness.forward_distance reads every schema key from one field list, defaults from the "
    "schema") {
  CHECK(morphodev::testing::field_list_mismatches<
            morphodev::forward_distance::ForwardDistanceParameters>(kName) == "");
}
