// development.growth, loaded from the build's plugin folder through the registry: its defaults.
// What it shares with every LinearDevelopment plugin is in
// tests/support/linear_development_test.cpp.

#include <catch2/catch.hpp>

#include "morphodev/development.hpp"
#include "plugin_test_support.hpp"

using morphodev::testing::at;

TEST_CASE("development.growth fills the study's defaults") {
  const nlohmann::json resolved = morphodev::testing::resolve(
      morphodev::PluginKind::kDevelopment, "development.growth", nlohmann::json::object());
  CHECK(resolved.at("parameter") == "leg_extension");
  CHECK(resolved.at("start").get<double>() == Approx(0.0));
  CHECK(resolved.at("end").get<double>() == Approx(0.075));
  CHECK(resolved.at("generations").get<int>() == 60);
}

TEST_CASE("development.growth defaults grow leg_extension from 0 to 0.075 by generation 60") {
  const auto growth = morphodev::testing::make<morphodev::DevelopmentStrategy>(
      "development.growth", nlohmann::json::object());
  const auto g0 = at(*growth, 0);
  REQUIRE(g0.size() == 1);
  CHECK(g0.at("leg_extension") == Approx(0.0));
  CHECK(at(*growth, 30).at("leg_extension") == Approx(0.0375));
  CHECK(at(*growth, 60).at("leg_extension") == Approx(0.075));
  CHECK(at(*growth, 120).at("leg_extension") == Approx(0.075));
}
