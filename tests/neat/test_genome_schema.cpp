#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>

#include "morphodev/neat/genome.hpp"
#include "morphodev/neat/innovation_database.hpp"
#include "morphodev/neat/rng.hpp"

using namespace morphodev::neat;

TEST_CASE("genome schema: every key Genome::to_json writes is declared in the schema") {
  std::ifstream in(std::string(MORPHODEV_SOURCE_DIR) + "/schemas/genome.schema.json");
  REQUIRE(in.good());
  const nlohmann::json schema = nlohmann::json::parse(in);
  NeatParameters p;
  p.compatibility_mutation_num = true;  // writes a link's mutation_num too
  InnovationDatabase db(5);
  Rng rng(2);
  Genome g = Genome::minimal(3, 2, p, db, rng);
  for (int i = 0; i < 10; ++i) g.mutate(p, db, rng);
  REQUIRE(g.num_hidden() > 0);
  REQUIRE(g.mutate_add_neuron(p, db, rng));
  const nlohmann::json j = g.to_json();
  REQUIRE(j.dump().find("mutation_num") != std::string::npos);
  const auto& props = schema.at("properties");
  for (auto it = j.begin(); it != j.end(); ++it) REQUIRE(props.contains(it.key()));
  const auto& neuron_props = props.at("neurons").at("items").at("properties");
  for (const auto& n : j.at("neurons")) {
    for (auto it = n.begin(); it != n.end(); ++it) REQUIRE(neuron_props.contains(it.key()));
    REQUIRE(neuron_props.at("type").at("enum").get<std::vector<std::string>>().size() == 4);
  }
  const auto& link_props = props.at("links").at("items").at("properties");
  for (const auto& l : j.at("links")) {
    for (auto it = l.begin(); it != l.end(); ++it) REQUIRE(link_props.contains(it.key()));
  }
  std::vector<std::string> activations =
      neuron_props.at("activation").at("enum").get<std::vector<std::string>>();
  for (Activation a : {Activation::unsigned_sigmoid, Activation::signed_sigmoid, Activation::tanh,
                       Activation::linear, Activation::relu}) {
    REQUIRE(std::find(activations.begin(), activations.end(), activation_name(a)) !=
            activations.end());
  }
}
