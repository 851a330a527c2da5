// Every broken fixture library is refused with its file and its own reason; the host survives.

#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "fixture_path.hpp"
#include "morphodev/physics.hpp"
#include "morphodev/version.hpp"

using Catch::Contains;
using morphodev::PluginRegistry;

namespace {

/// The single refusal of a one-library case, checked to name its file.
morphodev::PluginRefusal only_refusal(const PluginRegistry& registry, const std::string& file) {
  REQUIRE(registry.plugins().empty());
  REQUIRE(registry.refusals().size() == 1);
  const morphodev::PluginRefusal& refusal = registry.refusals().front();
  CHECK(refusal.library.filename() == file);
  CHECK_THAT(refusal.reason, Contains(file));
  return refusal;
}

}  // namespace

TEST_CASE("a library built for another ABI version is refused at the probe") {
  // Its descriptor and factory abort(): reaching this test's end shows they were never called.
  const auto refusal = only_refusal(fixture::discover("wrong_abi"), "libfixture_wrong_abi.so");
  CHECK_THAT(refusal.reason,
             Contains("ABI version " + std::to_string(morphodev::kAbiVersion + 998)));
}

TEST_CASE("a library whose layout record differs is refused naming the type and both sizes") {
  // Its descriptor and factory abort(): reaching this test's end shows they were never called.
  const auto file = fixture::folder("wrong_layout") / "libfixture_wrong_layout.so";
  const auto refusal = only_refusal(fixture::discover("wrong_layout"), file.filename().string());
  const std::string size = std::to_string(sizeof(morphodev::Simulation));
  const std::string larger = std::to_string(sizeof(morphodev::Simulation) + 8);
  const std::string alignment = std::to_string(alignof(morphodev::Simulation));
  CHECK(refusal.reason == file.string() + ": ABI layout mismatch: morphodev::Simulation is " +
                              larger + " bytes (alignment " + alignment + ") in the plugin, " +
                              size + " bytes (alignment " + alignment +
                              ") in this morphodev; rebuild the plugin against this morphodev's "
                              "SDK with the same compiler settings and standard library");
}

TEST_CASE("a library without a layout record is refused before its descriptor is read") {
  const auto refusal = only_refusal(fixture::discover("no_layout"), "libfixture_no_layout.so");
  CHECK_THAT(refusal.reason,
             Contains("no layout record") && Contains("morphodev_plugin_layout symbol is missing"));
}

#if defined(__GLIBCXX__) && _GLIBCXX_USE_CXX11_ABI
TEST_CASE("a plugin built with the pre-C++11 std::string ABI is refused naming both") {
  // The good fixture's source, compiled with -D_GLIBCXX_USE_CXX11_ABI=0: a real build with
  // other flags, registered by the ordinary macro.
  const auto refusal =
      only_refusal(fixture::discover("old_string_abi"), "libfixture_old_string_abi.so");
  CHECK_THAT(refusal.reason,
             Contains("ABI layout mismatch: standard library libstdc++ (pre-C++11 ABI) in the "
                      "plugin, libstdc++ (C++11 ABI) in this morphodev"));
  CHECK_THAT(refusal.reason,
             Contains("; std::string is 8 bytes (alignment 8) in the plugin, " +
                      std::to_string(sizeof(std::string)) + " bytes (alignment " +
                      std::to_string(alignof(std::string)) + ") in this morphodev"));
  CHECK_THAT(refusal.reason, Contains("morphodev::RobotInstance is "));
}
#endif

TEST_CASE("a library without a descriptor is refused") {
  const auto refusal =
      only_refusal(fixture::discover("no_descriptor"), "libfixture_no_descriptor.so");
  CHECK_THAT(refusal.reason, Contains("morphodev_plugin_descriptor") && Contains("missing"));
}

TEST_CASE("a shared library without plugin symbols and a text file named .so are refused") {
  const PluginRegistry registry = fixture::discover("not_a_plugin");
  CHECK(registry.plugins().empty());
  REQUIRE(registry.refusals().size() == 2);
  for (const morphodev::PluginRefusal& refusal : registry.refusals()) {
    INFO(refusal.reason);
    CHECK_THAT(refusal.reason, Contains(refusal.library.filename().string()));
    if (refusal.library.filename() == "libfake.so") {
      CHECK_THAT(refusal.reason, Contains("not a loadable shared library"));
    } else {
      CHECK(refusal.library.filename() == "libfixture_not_a_plugin.so");
      CHECK_THAT(refusal.reason, Contains("not a morphodev plugin"));
    }
  }
}

TEST_CASE("a parameters schema that is not valid JSON is refused") {
  const auto refusal = only_refusal(fixture::discover("bad_schema"), "libfixture_bad_schema.so");
  CHECK_THAT(refusal.reason,
             Contains("development.fixture_bad_schema") && Contains("not valid JSON"));
}

TEST_CASE("a descriptor whose kind does not match its name is refused") {
  const auto refusal = only_refusal(fixture::discover("wrong_kind"), "libfixture_wrong_kind.so");
  CHECK_THAT(refusal.reason, Contains("development.fixture_wrong_kind") && Contains("fitness"));
}

TEST_CASE("a plugin name that is not dotted is refused") {
  const auto refusal = only_refusal(fixture::discover("undotted"), "libfixture_undotted.so");
  CHECK_THAT(refusal.reason, Contains("fixtureundotted") && Contains("dotted"));
}

TEST_CASE("of two libraries with the same plugin name the second is refused naming the first") {
  const PluginRegistry registry = fixture::discover("duplicate");
  REQUIRE(registry.plugins().size() == 1);
  REQUIRE(registry.refusals().size() == 1);
  const morphodev::PluginInfo& kept = registry.plugins().front();
  const morphodev::PluginRefusal& refused = registry.refusals().front();
  CHECK(kept.name == "development.fixture_duplicate");
  CHECK(kept.library != refused.library);
  CHECK_THAT(refused.reason, Contains("duplicate") && Contains("development.fixture_duplicate") &&
                                 Contains(kept.library.string()));
  // The kept one is the one whose description names its copy, i.e. really loaded from kept.library.
  const std::string copy = kept.library.filename() == "libfixture_duplicate_a.so" ? "a" : "b";
  CHECK_THAT(kept.description, Catch::EndsWith("copy " + copy));
}

TEST_CASE("inspect() throws a PluginError naming the file and the reason") {
  const auto file = fixture::folder("no_descriptor") / "libfixture_no_descriptor.so";
  CHECK_THROWS_AS(PluginRegistry::inspect(file), morphodev::PluginError);
  CHECK_THROWS_WITH(PluginRegistry::inspect(file),
                    Contains(file.string()) && Contains("morphodev_plugin_descriptor"));
}

TEST_CASE("scanning every fixture folder at once refuses each broken library and keeps the rest") {
  std::vector<std::filesystem::path> path;
  for (const char* name :
       {"good", "throws", "wrong_kind", "undotted", "bad_schema", "duplicate", "wrong_abi",
        "wrong_layout", "no_layout", "old_string_abi", "no_descriptor", "not_a_plugin"}) {
    path.push_back(fixture::folder(name));
  }
  path.push_back(fixture::folder("no_such_case"));  // a missing folder is no error
  const PluginRegistry registry = PluginRegistry::discover(path);
  std::vector<std::string> names;
  for (const auto& info : registry.plugins()) names.push_back(info.name);
  CHECK(names == std::vector<std::string>{"development.fixture_duplicate",
                                          "development.fixture_good",
                                          "development.fixture_throws"});
  // wrong_kind, undotted, bad_schema, one duplicate, wrong_abi, wrong_layout, no_layout,
  // old_string_abi, no_descriptor, two not_a_plugin.
  CHECK(registry.refusals().size() == 11);
  std::set<std::string> reasons;
  for (const auto& refusal : registry.refusals()) {
    CHECK_THAT(refusal.reason, Contains(refusal.library.string()));
    reasons.insert(refusal.reason.substr(refusal.library.string().size()));
  }
  CHECK(reasons.size() == registry.refusals().size());  // each its own reason
}
