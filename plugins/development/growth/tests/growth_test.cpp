// development.growth, loaded from the build's plugin folder through the registry.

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

constexpr const char* kName = "development.growth";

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

TEST_CASE("development.growth is found as a development plugin") {
  const morphodev::PluginInfo* info = registry().find(kName);
  REQUIRE(info != nullptr);
  CHECK(info->kind == PluginKind::kDevelopment);
  CHECK(info->library.filename().string().find("growth") != std::string::npos);
}

TEST_CASE("development.growth fills the study's defaults") {
  const nlohmann::json resolved = resolve(nlohmann::json::object());
  CHECK(resolved.at("parameter") == "leg_extension");
  CHECK(resolved.at("start").get<double>() == Approx(0.0));
  CHECK(resolved.at("end").get<double>() == Approx(0.075));
  CHECK(resolved.at("generations").get<int>() == 60);
}

TEST_CASE("development.growth defaults grow leg_extension from 0 to 0.075 by generation 60") {
  const auto growth = make(nlohmann::json::object());
  const auto g0 = at(*growth, 0);
  REQUIRE(g0.size() == 1);
  CHECK(g0.at("leg_extension") == Approx(0.0));
  CHECK(at(*growth, 30).at("leg_extension") == Approx(0.0375));
  CHECK(at(*growth, 60).at("leg_extension") == Approx(0.075));
  CHECK(at(*growth, 120).at("leg_extension") == Approx(0.075));
}

TEST_CASE("development.growth follows a custom decreasing schedule at 0, N/2, N and 2N") {
  const double start = 0.2;
  const double end = -0.1;
  const int n = 10;
  const auto growth =
      make({{"parameter", "body_length"}, {"start", start}, {"end", end}, {"generations", n}});
  for (int g : {0, n / 2, n, 2 * n, 3}) {
    const double expected = start + (end - start) * std::min(static_cast<double>(g) / n, 1.0);
    INFO("generation " << g);
    const auto values = at(*growth, g);
    REQUIRE(values.count("body_length") == 1);
    CHECK(values.at("body_length") == Approx(expected));
    CHECK(values.count("leg_extension") == 0);
  }
}

TEST_CASE("development.growth with N = 0 is at the end value from generation 0") {
  const auto growth = make({{"generations", 0}, {"end", 0.05}});
  CHECK(at(*growth, 0).at("leg_extension") == Approx(0.05));
  CHECK(at(*growth, 7).at("leg_extension") == Approx(0.05));
}

TEST_CASE("development.growth does not depend on time within the evaluation") {
  const auto growth = make(nlohmann::json::object());
  DevelopmentClock early{30, 300, 0.0};
  DevelopmentClock late{30, 300, 2.9};
  CHECK_FALSE(growth->changes_within_evaluation());
  CHECK(growth->at(early).at("leg_extension") == Approx(growth->at(late).at("leg_extension")));
}

TEST_CASE("development.growth rejects an unknown parameter key with its pointer") {
  try {
    resolve({{"speed", 1.0}});
    FAIL("an unknown key was accepted");
  } catch (const InputError& e) {
    CHECK(mentions(e, "/development/params", "speed"));
  }
}

TEST_CASE("development.growth rejects a negative or fractional number of generations") {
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

TEST_CASE("development.growth refuses bad parameters given to create() directly") {
  // create() without resolve_parameters(): the registry checks the schema there too.
  CHECK_THROWS_WITH(registry().create<DevelopmentStrategy>(kName, {{"generations", -3}}),
                    Catch::Contains("/generations"));
  CHECK_THROWS_WITH(registry().create<DevelopmentStrategy>(kName, {{"start", "zero"}}),
                    Catch::Contains("/start"));
  CHECK_THROWS_WITH(registry().create<DevelopmentStrategy>(kName, {{"parameter", ""}}),
                    Catch::Contains("/parameter"));
}

TEST_CASE(
    "development.growth reads every schema key from one field list, defaults from the schema") {
  CHECK(morphodev::testing::field_list_mismatches<morphodev::LinearDevelopmentParameters>(kName) ==
        "");
}
