// development.motion_range, loaded from the build's plugin folder through the registry: its
// defaults. What it shares with every LinearDevelopment plugin is in
// tests/support/linear_development_test.cpp.

#include <catch2/catch.hpp>

#include "morphodev/development.hpp"
#include "plugin_test_support.hpp"

using morphodev::testing::at;

TEST_CASE("development.motion_range fills the study's defaults") {
  const nlohmann::json resolved = morphodev::testing::resolve(
      morphodev::PluginKind::kDevelopment, "development.motion_range", nlohmann::json::object());
  CHECK(resolved.at("parameter") == "motion_range_scale");
  CHECK(resolved.at("start").get<double>() == Approx(0.5));
  CHECK(resolved.at("end").get<double>() == Approx(1.0));
  CHECK(resolved.at("generations").get<int>() == 60);
}

TEST_CASE(
    "development.motion_range defaults widen the range scale from 0.5 to 1 by generation 60") {
  const auto mr = morphodev::testing::make<morphodev::DevelopmentStrategy>(
      "development.motion_range", nlohmann::json::object());
  const auto g0 = at(*mr, 0);
  REQUIRE(g0.size() == 1);
  CHECK(g0.at("motion_range_scale") == Approx(0.5));
  CHECK(at(*mr, 30).at("motion_range_scale") == Approx(0.75));
  CHECK(at(*mr, 60).at("motion_range_scale") == Approx(1.0));
  CHECK(at(*mr, 120).at("motion_range_scale") == Approx(1.0));
}
