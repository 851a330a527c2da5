// development.none, loaded from the build's plugin folder through the registry.

#include <catch2/catch.hpp>

#include "../none_parameters.hpp"
#include "morphodev/development.hpp"
#include "morphodev/plugin_registry.hpp"
#include "plugin_test_support.hpp"

namespace {

using morphodev::DevelopmentClock;
using morphodev::DevelopmentStrategy;
using morphodev::InputError;
using morphodev::PluginKind;
using morphodev::PluginRegistry;

constexpr const char* kName = "development.none";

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

TEST_CASE("development.none is found as a development plugin") {
  const morphodev::PluginInfo* info = registry().find(kName);
  REQUIRE(info != nullptr);
  CHECK(info->kind == PluginKind::kDevelopment);
}

TEST_CASE("development.none leaves every parameter at the robot file's default") {
  const auto none = make(nlohmann::json::object());
  for (int g : {0, 30, 60, 120}) {
    INFO("generation " << g);
    CHECK(at(*none, g).empty());
  }
}

TEST_CASE("development.none pins named parameters to fixed values at every generation") {
  const auto none = make({{"values", {{"leg_extension", 0.05}, {"motion_range_scale", 0.8}}}});
  for (int g : {0, 30, 60, 120}) {
    INFO("generation " << g);
    const auto values = at(*none, g);
    REQUIRE(values.size() == 2);
    CHECK(values.at("leg_extension") == Approx(0.05));
    CHECK(values.at("motion_range_scale") == Approx(0.8));
  }
}

TEST_CASE("development.none rejects an unknown parameter key with its pointer") {
  try {
    resolve({{"generations", 60}});
    FAIL("an unknown key was accepted");
  } catch (const InputError& e) {
    CHECK(mentions(e, "/development/params", "generations"));
  }
}

TEST_CASE("development.none rejects a pinned value that is not a number") {
  try {
    resolve({{"values", {{"leg_extension", "long"}}}});
    FAIL("a string value was accepted");
  } catch (const InputError& e) {
    CHECK(mentions(e, "/development/params/values", ""));
  }
}

TEST_CASE("development.none refuses bad values given to create() directly") {
  // create() without resolve_parameters(): the registry checks the schema there too.
  CHECK_THROWS_WITH(
      registry().create<DevelopmentStrategy>(kName, {{"values", {{"leg_extension", "long"}}}}),
      Catch::Contains("/values/leg_extension"));
  CHECK_THROWS_WITH(registry().create<DevelopmentStrategy>(kName, {{"values", 3}}),
                    Catch::Contains("/values"));
}

TEST_CASE("development.none reads every schema key from one field list, defaults from the schema") {
  CHECK(morphodev::testing::field_list_mismatches<morphodev::none::NoneParameters>(kName) == "");
}
