#include <catch2/catch.hpp>

#include "ode_parameters.hpp"

using morphodev::ode::OdeParameters;
using morphodev::ode::parse_parameters;

TEST_CASE("ode parameters: every schema property has a default, and the field list reads each",
          "[ode]") {
  const nlohmann::json schema = nlohmann::json::parse(morphodev::ode::kParametersSchema);
  CHECK(schema.at("additionalProperties") == false);
  nlohmann::json defaults = nlohmann::json::object();
  for (const auto& item : schema.at("properties").items()) {
    REQUIRE(item.value().contains("default"));
    defaults[item.key()] = item.value().at("default");
  }
  const OdeParameters p = parse_parameters(nlohmann::json::object());
  CHECK(p.solver_iterations == defaults.at("solver_iterations").get<int>());
  CHECK(p.direct_solver == (defaults.at("solver") == "direct"));
  CHECK(p.friction == defaults.at("friction").get<double>());
  CHECK(p.contact_cfm == defaults.at("contact_cfm").get<double>());
  CHECK(p.merge_locked_joints == defaults.at("merge_locked_joints").get<bool>());
  size_t listed = 1;  // "solver"
  OdeParameters q;
  morphodev::ode::for_each_field(q, [&](const char* key, auto&) {
    CHECK(defaults.contains(key));
    ++listed;
  });
  CHECK(listed == defaults.size());  // every key has its field
}

TEST_CASE("ode parameters: given values are read, missing ones take the schema's defaults",
          "[ode]") {
  const OdeParameters p = parse_parameters(
      {{"solver_iterations", 7}, {"friction", 0.4}, {"solver", "direct"}, {"max_contacts", 2}});
  CHECK(p.solver_iterations == 7);
  CHECK(p.friction == 0.4);
  CHECK(p.direct_solver);
  CHECK(p.max_contacts == 2);
  CHECK(p.erp == parse_parameters({}).erp);
  CHECK(p.erp == 0.2);
}
