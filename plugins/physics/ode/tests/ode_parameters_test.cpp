#include <catch2/catch.hpp>

#include "morphodev/errors.hpp"
#include "ode_parameters.hpp"

using morphodev::InputError;
using morphodev::ode::OdeParameters;
using morphodev::ode::parse_parameters;

TEST_CASE("ode parameters: the schema is JSON whose defaults are the typed defaults", "[ode]") {
  const nlohmann::json schema = nlohmann::json::parse(morphodev::ode::kParametersSchema);
  CHECK(schema.at("additionalProperties") == false);
  nlohmann::json defaults = nlohmann::json::object();
  for (const auto& item : schema.at("properties").items()) {
    REQUIRE(item.value().contains("default"));
    defaults[item.key()] = item.value().at("default");
  }
  const OdeParameters from_schema = parse_parameters(defaults);
  const OdeParameters typed;
  CHECK(from_schema.solver_iterations == typed.solver_iterations);
  CHECK(from_schema.direct_solver == typed.direct_solver);
  CHECK(from_schema.friction == typed.friction);
  CHECK(from_schema.max_contacts == typed.max_contacts);
  CHECK(from_schema.contact_cfm == typed.contact_cfm);
  CHECK(from_schema.contact_surface_layer == typed.contact_surface_layer);
  CHECK(from_schema.merge_locked_joints == typed.merge_locked_joints);
}

TEST_CASE("ode parameters: given values are read, missing ones keep defaults", "[ode]") {
  const OdeParameters p = parse_parameters(
      {{"solver_iterations", 7}, {"friction", 0.4}, {"solver", "direct"}, {"max_contacts", 2}});
  CHECK(p.solver_iterations == 7);
  CHECK(p.friction == 0.4);
  CHECK(p.direct_solver);
  CHECK(p.max_contacts == 2);
  CHECK(p.erp == OdeParameters{}.erp);
}

TEST_CASE("ode parameters: bad values throw InputError naming the parameter", "[ode]") {
  const auto pointer_of = [](const nlohmann::json& params) {
    try {
      parse_parameters(params);
    } catch (const InputError& e) {
      return e.problems().at(0).pointer;
    }
    return std::string("no error");
  };
  CHECK(pointer_of({{"friction", -1.0}}) == "/friction");
  CHECK(pointer_of({{"solver_iterations", 0}}) == "/solver_iterations");
  CHECK(pointer_of({{"solver_iterations", 2.5}}) == "/solver_iterations");
  CHECK(pointer_of({{"solver", "magic"}}) == "/solver");
  CHECK(pointer_of({{"frction", 1.0}}) == "/frction");
  CHECK(pointer_of({{"merge_locked_joints", 1}}) == "/merge_locked_joints");
}
