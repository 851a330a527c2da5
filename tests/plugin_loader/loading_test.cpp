// Loading and creating plugins: the good fixture, a throwing factory, lifetimes, names, kinds.

#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "fixture_path.hpp"
#include "morphodev/development.hpp"
#include "morphodev/fitness.hpp"
#include "morphodev/physics.hpp"

using Catch::Contains;
using morphodev::DevelopmentStrategy;
using morphodev::PluginKind;
using morphodev::PluginRegistry;

namespace {

constexpr const char* kGood = "development.fixture_good";

nlohmann::json resolve_good(const PluginRegistry& registry, const nlohmann::json& params) {
  return registry.resolve_parameters(PluginKind::kDevelopment, kGood, params, "exp.json",
                                     "/development");
}

}  // namespace

TEST_CASE("the good fixture plugin is accepted with its descriptor") {
  const PluginRegistry registry = fixture::discover("good");
  CHECK(registry.refusals().empty());
  const morphodev::PluginInfo* info = registry.find(kGood);
  REQUIRE(info != nullptr);
  CHECK(info->kind == PluginKind::kDevelopment);
  CHECK(info->version == "2.3.4");
  CHECK(info->description == "A good fixture plugin");
  CHECK(info->library == fixture::folder("good") / "libfixture_good.so");
  CHECK(info->parameters_schema.at("properties").contains("value"));
  CHECK(registry.names(PluginKind::kDevelopment) == std::vector<std::string>{kGood});
  CHECK(registry.names(PluginKind::kFitness).empty());
}

TEST_CASE("a plugin object is built from its resolved parameters") {
  const PluginRegistry registry = fixture::discover("good");
  const nlohmann::json defaults = resolve_good(registry, nlohmann::json::object());
  CHECK(defaults.at("value").get<double>() == Approx(1.5));
  const auto strategy =
      registry.create<DevelopmentStrategy>(kGood, resolve_good(registry, {{"value", -4.25}}));
  REQUIRE(strategy != nullptr);
  const auto values = strategy->at({7, 10, 0.0});
  CHECK(values.at("fixture_parameter") == Approx(-4.25));
  CHECK(values.at("fixture_generation") == Approx(7.0));
}

TEST_CASE("create validates the parameters and fills the schema's defaults before the factory") {
  const PluginRegistry registry = fixture::discover("good");
  // The fixture's factory reads "value" without a fallback: the default must arrive.
  const auto strategy = registry.create<DevelopmentStrategy>(kGood, nlohmann::json::object());
  CHECK(strategy->at({1, 10, 0.0}).at("fixture_parameter") == Approx(1.5));
  CHECK_THROWS_AS(registry.create<DevelopmentStrategy>(kGood, {{"value", "high"}}),
                  morphodev::InputError);
  CHECK_THROWS_AS(registry.create<DevelopmentStrategy>(kGood, {{"valu", 1.0}}),
                  morphodev::InputError);
}

TEST_CASE("a plugin object keeps working after its registry is destroyed") {
  std::shared_ptr<DevelopmentStrategy> strategy;
  {
    const PluginRegistry registry = fixture::discover("good");
    strategy =
        registry.create<DevelopmentStrategy>(kGood, resolve_good(registry, {{"value", 2.0}}));
  }
  // The library must still be mapped: at() and the destructor are code inside it.
  CHECK(strategy->at({3, 10, 0.0}).at("fixture_parameter") == Approx(2.0));
  strategy.reset();
  SUCCEED("destroyed after the registry without crashing");
}

TEST_CASE("a throwing factory gives a PluginError with the plugin's message") {
  const PluginRegistry registry = fixture::discover("throws");
  REQUIRE(registry.find("development.fixture_throws") != nullptr);
  CHECK_THROWS_AS(registry.create<DevelopmentStrategy>("development.fixture_throws", {}),
                  morphodev::PluginError);
  CHECK_THROWS_WITH(
      registry.create<DevelopmentStrategy>("development.fixture_throws", {}),
      Contains("development.fixture_throws") && Contains("deliberately refuses to be built"));
}

TEST_CASE("an unknown plugin name is an InputError listing the valid names") {
  const PluginRegistry registry =
      PluginRegistry::discover({fixture::folder("good"), fixture::folder("throws")});
  try {
    registry.resolve_parameters(PluginKind::kDevelopment, "development.fixture_nope", {},
                                "exp.json", "/development");
    FAIL("an unknown name was accepted");
  } catch (const morphodev::InputError& e) {
    REQUIRE(e.problems().size() == 1);
    const morphodev::Problem& p = e.problems().front();
    CHECK(p.file == "exp.json");
    CHECK_THAT(p.pointer, Catch::StartsWith("/development"));
    CHECK_THAT(p.message, Contains("development.fixture_nope") && Contains(kGood) &&
                              Contains("development.fixture_throws"));
  }
}

TEST_CASE("asking for a plugin of the wrong kind is an error") {
  const PluginRegistry registry = fixture::discover("good");
  CHECK_THROWS_AS(
      registry.resolve_parameters(PluginKind::kFitness, kGood, {}, "exp.json", "/fitness"),
      morphodev::InputError);
  const nlohmann::json resolved = resolve_good(registry, nlohmann::json::object());
  CHECK_THROWS_WITH(registry.create<morphodev::FitnessFunction>(kGood, resolved),
                    Contains(kGood) && Contains("development"));
  CHECK_THROWS_AS(registry.create<morphodev::PhysicsBackend>(kGood, resolved), std::exception);
}

TEST_CASE("parameters against the plugin's schema are checked with their pointer") {
  const PluginRegistry registry = fixture::discover("good");
  try {
    resolve_good(registry, {{"value", "high"}});
    FAIL("a string was accepted for a number");
  } catch (const morphodev::InputError& e) {
    REQUIRE_FALSE(e.problems().empty());
    CHECK_THAT(e.problems().front().pointer, Catch::StartsWith("/development/params/value"));
  }
}
