// development.motion_range, loaded from the build's plugin folder through the registry.

#include <algorithm>

#include <catch2/catch.hpp>

#include "morphodev/development.hpp"
#include "morphodev/plugin_registry.hpp"
#include "morphodev/schedule.hpp"
#include "plugin_test_support.hpp"

namespace {

using morphodev::DevelopmentClock;
using morphodev::DevelopmentStrategy;
using morphodev::InputError;
using morphodev::PluginKind;
using morphodev::PluginRegistry;

constexpr const char* kName = "development.motion_range";

const PluginRegistry& registry() {
  return morphodev::testing::build_plugins();
}

nlohmann::json resolve(const nlohmann::json& params) {
  return morphodev::testing::resolve(PluginKind::kDevelopment, kName, params);
}

std::shared_ptr<DevelopmentStrategy> make(const nlohmann::json& params) {
  return morphodev::testing::make<DevelopmentStrategy>(kName, params);
}

using morphodev::testing::at;

using morphodev::testing::mentions;

}  // namespace

TEST_CASE("development.motion_range is found as a development plugin") {
  const morphodev::PluginInfo* info = registry().find(kName);
  REQUIRE(info != nullptr);
  CHECK(info->kind == PluginKind::kDevelopment);
  CHECK(info->library.filename().string().find("motion_range") != std::string::npos);
}

TEST_CASE("development.motion_range fills the study's defaults") {
  const nlohmann::json resolved = resolve(nlohmann::json::object());
  CHECK(resolved.at("parameter") == "motion_range_scale");
  CHECK(resolved.at("start").get<double>() == Approx(0.5));
  CHECK(resolved.at("end").get<double>() == Approx(1.0));
  CHECK(resolved.at("generations").get<int>() == 60);
}

TEST_CASE(
    "development.motion_range defaults widen the range scale from 0.5 to 1 by generation 60") {
  const auto mr = make(nlohmann::json::object());
  const auto g0 = at(*mr, 0);
  REQUIRE(g0.size() == 1);
  CHECK(g0.at("motion_range_scale") == Approx(0.5));
  CHECK(at(*mr, 30).at("motion_range_scale") == Approx(0.75));
  CHECK(at(*mr, 60).at("motion_range_scale") == Approx(1.0));
  CHECK(at(*mr, 120).at("motion_range_scale") == Approx(1.0));
}

TEST_CASE("development.motion_range follows a custom decreasing schedule at 0, N/2, N and 2N") {
  const double start = 0.2;
  const double end = -0.1;
  const int n = 10;
  const auto mr =
      make({{"parameter", "joint_scale"}, {"start", start}, {"end", end}, {"generations", n}});
  for (int g : {0, n / 2, n, 2 * n, 3}) {
    const double expected = start + (end - start) * std::min(static_cast<double>(g) / n, 1.0);
    INFO("generation " << g);
    const auto values = at(*mr, g);
    REQUIRE(values.count("joint_scale") == 1);
    CHECK(values.at("joint_scale") == Approx(expected));
    CHECK(values.count("motion_range_scale") == 0);
  }
}

TEST_CASE("development.motion_range with N = 0 is at the end value from generation 0") {
  const auto mr = make({{"generations", 0}, {"end", 0.9}});
  CHECK(at(*mr, 0).at("motion_range_scale") == Approx(0.9));
  CHECK(at(*mr, 7).at("motion_range_scale") == Approx(0.9));
}

TEST_CASE("development.motion_range does not depend on time within the evaluation") {
  const auto mr = make(nlohmann::json::object());
  DevelopmentClock early{30, 300, 0.0};
  DevelopmentClock late{30, 300, 2.9};
  CHECK_FALSE(mr->changes_within_evaluation());
  CHECK(mr->at(early).at("motion_range_scale") == Approx(mr->at(late).at("motion_range_scale")));
}

TEST_CASE("development.motion_range rejects an unknown parameter key with its pointer") {
  try {
    resolve({{"speed", 1.0}});
    FAIL("an unknown key was accepted");
  } catch (const InputError& e) {
    CHECK(mentions(e, "/development/params", "speed"));
  }
}

TEST_CASE("development.motion_range rejects a negative or fractional number of generations") {
  for (const nlohmann::json& bad :
       {nlohmann::json(-1), nlohmann::json(2.5), nlohmann::json("60")}) {
    INFO("generations = " << bad.dump());
    try {
      resolve({{"generations", bad}});
      FAIL("a bad generations value was accepted");
    } catch (const InputError& e) {
      CHECK(mentions(e, "/development/params/generations", ""));
    }
  }
}

TEST_CASE(
    "development.motion_range reads every schema key from one field list, defaults from the "
    "schema") {
  CHECK(morphodev::testing::field_list_mismatches<morphodev::LinearDevelopmentParameters>(kName) ==
        "");
}
