// development.none, loaded from the build's plugin folder through the registry.

#include <catch2/catch.hpp>

#include "morphodev/development.hpp"
#include "morphodev/plugin_registry.hpp"

namespace {

using morphodev::DevelopmentClock;
using morphodev::DevelopmentStrategy;
using morphodev::InputError;
using morphodev::PluginKind;
using morphodev::PluginRegistry;

constexpr const char* kName = "development.none";

const PluginRegistry& registry() {
  static const PluginRegistry r = PluginRegistry::discover({MORPHODEV_BINARY_DIR "/plugins"});
  return r;
}

nlohmann::json resolve(const nlohmann::json& params) {
  return registry().resolve_parameters(PluginKind::kDevelopment, kName, params, "test.json",
                                       "/development");
}

std::shared_ptr<DevelopmentStrategy> make(const nlohmann::json& params) {
  return registry().create<DevelopmentStrategy>(kName, resolve(params));
}

morphodev::MorphologyParameters at(const DevelopmentStrategy& s, int generation) {
  DevelopmentClock clock;
  clock.generation = generation;
  clock.total_generations = 300;
  return s.at(clock);
}

bool mentions(const InputError& e, const std::string& pointer, const std::string& word) {
  for (const morphodev::Problem& p : e.problems()) {
    if (p.pointer.rfind(pointer, 0) == 0 && p.to_string().find(word) != std::string::npos) {
      return true;
    }
  }
  return false;
}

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

TEST_CASE("development.none refuses bad values that skipped validation") {
  // create() without resolve_parameters(): the plugin itself still checks what it reads.
  CHECK_THROWS_WITH(
      registry().create<DevelopmentStrategy>(kName, {{"values", {{"leg_extension", "long"}}}}),
      Catch::Contains("/values/leg_extension"));
  CHECK_THROWS_WITH(registry().create<DevelopmentStrategy>(kName, {{"values", 3}}),
                    Catch::Contains("/values"));
}
