// The behaviour every LinearDevelopment plugin shares (development.growth,
// development.motion_range), compiled into each plugin's test program with
// MORPHODEV_LINEAR_PLUGIN naming the plugin under test; each plugin's own file tests its defaults.

#include <algorithm>
#include <string>

#include <catch2/catch.hpp>

#include "morphodev/development.hpp"
#include "morphodev/plugin_registry.hpp"
#include "morphodev/schedule.hpp"
#include "plugin_test_support.hpp"

namespace {

using morphodev::DevelopmentClock;
using morphodev::DevelopmentStrategy;
using morphodev::InputError;
using morphodev::testing::at;
using morphodev::testing::mentions;
using nlohmann::json;

constexpr const char* kName = MORPHODEV_LINEAR_PLUGIN;

std::shared_ptr<DevelopmentStrategy> make(const json& params) {
  return morphodev::testing::make<DevelopmentStrategy>(kName, params);
}

json resolve(const json& params) {
  return morphodev::testing::resolve(morphodev::PluginKind::kDevelopment, kName, params);
}

}  // namespace

TEST_CASE("linear development: is found as a development plugin") {
  const morphodev::PluginInfo* info = morphodev::testing::build_plugins().find(kName);
  REQUIRE(info != nullptr);
  CHECK(info->kind == morphodev::PluginKind::kDevelopment);
  const std::string short_name = std::string(kName).substr(std::string("development.").size());
  CHECK(info->library.filename().string().find(short_name) != std::string::npos);
}

TEST_CASE("linear development: follows a custom decreasing schedule at 0, N/2, N and 2N") {
  const double start = 0.2;
  const double end = -0.1;
  const int n = 10;
  const auto strategy =
      make({{"parameter", "body_length"}, {"start", start}, {"end", end}, {"generations", n}});
  const std::string usual = resolve(json::object()).at("parameter");
  for (int g : {0, n / 2, n, 2 * n, 3}) {
    const double expected = start + (end - start) * std::min(static_cast<double>(g) / n, 1.0);
    INFO("generation " << g);
    const auto values = at(*strategy, g);
    REQUIRE(values.count("body_length") == 1);
    CHECK(values.at("body_length") == Approx(expected));
    CHECK(values.count(usual) == 0);
  }
}

TEST_CASE("linear development: with N = 0 it is at the end value from generation 0") {
  const auto strategy = make({{"parameter", "p"}, {"generations", 0}, {"end", 0.05}});
  CHECK(at(*strategy, 0).at("p") == Approx(0.05));
  CHECK(at(*strategy, 7).at("p") == Approx(0.05));
}

TEST_CASE("linear development: does not depend on time within the evaluation") {
  const auto strategy = make({{"parameter", "p"}});
  const DevelopmentClock early{30, 300, 0.0};
  const DevelopmentClock late{30, 300, 2.9};
  CHECK_FALSE(strategy->changes_within_evaluation());
  CHECK(strategy->at(early).at("p") == Approx(strategy->at(late).at("p")));
}

TEST_CASE("linear development: rejects an unknown parameter key with its pointer") {
  try {
    resolve({{"speed", 1.0}});
    FAIL("an unknown key was accepted");
  } catch (const InputError& e) {
    CHECK(mentions(e, "/development/params", "speed"));
  }
}

TEST_CASE("linear development: rejects a negative or fractional number of generations") {
  for (const json& bad : {json(-1), json(2.5), json("60")}) {
    INFO("generations = " << bad.dump());
    try {
      resolve({{"generations", bad}});
      FAIL("a bad generations value was accepted");
    } catch (const InputError& e) {
      CHECK(mentions(e, "/development/params/generations", ""));
    }
  }
}

TEST_CASE("linear development: refuses bad parameters given to create() directly") {
  // create() without resolve_parameters(): the registry checks the schema there too.
  const morphodev::PluginRegistry& registry = morphodev::testing::build_plugins();
  CHECK_THROWS_WITH(registry.create<DevelopmentStrategy>(kName, {{"generations", -3}}),
                    Catch::Contains("/generations"));
  CHECK_THROWS_WITH(registry.create<DevelopmentStrategy>(kName, {{"start", "zero"}}),
                    Catch::Contains("/start"));
  CHECK_THROWS_WITH(registry.create<DevelopmentStrategy>(kName, {{"parameter", ""}}),
                    Catch::Contains("/parameter"));
}

TEST_CASE(
    "linear development: reads every schema key from one field list, defaults from the "
    "schema") {
  CHECK(morphodev::testing::field_list_mismatches<morphodev::LinearDevelopmentParameters>(kName) ==
        "");
}
