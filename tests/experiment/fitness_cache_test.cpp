#include <catch2/catch.hpp>

#include <sstream>

#include "morphodev/errors.hpp"
#include "morphodev/experiment/fitness_cache.hpp"
#include "morphodev/experiment/runner.hpp"
#include "morphodev/neat/innovation_database.hpp"
#include "morphodev/neat/population.hpp"
#include "morphodev/neat/rng.hpp"
#include "test_support.hpp"

using namespace morphodev;
using namespace morphodev::testing;
namespace fs = std::filesystem;

namespace {

neat::Genome some_genome(std::uint64_t seed) {
  neat::NeatParameters parameters;
  neat::InnovationDatabase innovations;
  neat::Rng rng(seed);
  return neat::Genome::minimal(2, 3, parameters, innovations, rng);
}

neat::Genome with_link_weight(const neat::Genome& genome, std::size_t link, double weight,
                              bool enabled) {
  neat::Genome copy;
  for (const neat::NeuronGene& n : genome.neurons()) copy.add_neuron(n);
  for (std::size_t i = 0; i < genome.links().size(); ++i) {
    neat::LinkGene l = genome.links()[i];
    if (i == link) {
      l.weight = weight;
      l.enabled = enabled;
    }
    copy.add_link(l);
  }
  return copy;
}

EvaluationResult result_with(double fitness) {
  EvaluationResult r;
  r.fitness = fitness;
  r.physics_steps = 7;
  return r;
}

/// generations.csv without the two columns that may differ between equal runs: the reused
/// count (second last) and the wall time (last).
std::string without_reuse_and_wall(const fs::path& file) {
  std::istringstream in(read_text(file));
  std::string line, result;
  while (std::getline(in, line)) {
    line = line.substr(0, line.rfind(','));
    result += line.substr(0, line.rfind(',')) + "\n";
  }
  return result;
}

/// Sum of the reused_evaluations column.
long reused_total(const fs::path& file) {
  std::istringstream in(read_text(file));
  std::string line;
  std::getline(in, line);
  REQUIRE(line.find(",failed_evaluations,reused_evaluations,wall_s") != std::string::npos);
  long total = 0;
  while (std::getline(in, line)) {
    line = line.substr(0, line.rfind(','));
    total += std::stol(line.substr(line.rfind(',') + 1));
  }
  return total;
}

RunOptions quiet(const fs::path& out, int threads, bool reuse) {
  RunOptions options;
  options.out = out;
  options.threads = threads;
  options.progress = false;
  options.reuse_fitness = reuse;
  return options;
}

}  // namespace

TEST_CASE("the evaluation key follows what the network reads and the morphology") {
  const neat::Genome genome = some_genome(3);
  const MorphologyParameters body{{"leg_extension", 0.05}};
  const EvaluationKey key = evaluation_key(body, genome);
  CHECK(evaluation_key(body, genome) == key);
  CHECK(evaluation_key(body, genome).hash == key.hash);
  // Another weight of an expressed link is another phenotype.
  const neat::Genome heavier = with_link_weight(genome, 0, genome.links()[0].weight + 0.25, true);
  CHECK_FALSE(evaluation_key(body, heavier) == key);
  // The weight of a disabled link is not read by the network.
  const neat::Genome off_a = with_link_weight(genome, 1, 0.5, false);
  const neat::Genome off_b = with_link_weight(genome, 1, -0.75, false);
  CHECK(evaluation_key(body, off_a) == evaluation_key(body, off_b));
  CHECK_FALSE(evaluation_key(body, off_a) == key);
  // Another body is another evaluation.
  CHECK_FALSE(evaluation_key({{"leg_extension", 0.06}}, genome) == key);
  CHECK_FALSE(evaluation_key({}, genome) == key);
  // Without neuron biases in the activation, genomes differing only in a bias are one network.
  neat::Genome biased;
  for (neat::NeuronGene n : genome.neurons()) {
    if (n.type == neat::NeuronType::output) n.bias += 0.5;
    biased.add_neuron(n);
  }
  for (const neat::LinkGene& l : genome.links()) biased.add_link(l);
  CHECK_FALSE(evaluation_key(body, biased) == key);
  CHECK(evaluation_key(body, biased, false) == evaluation_key(body, genome, false));
}

TEST_CASE("the fitness cache compares bytes on a hit and keeps only recent entries") {
  const MorphologyParameters body{{"leg_extension", 0.0}};
  const EvaluationKey a = evaluation_key(body, some_genome(1));
  EvaluationKey b = evaluation_key(body, some_genome(2));
  FitnessCache cache(42);
  cache.insert(a, result_with(1.5));
  REQUIRE(cache.find(a) != nullptr);
  CHECK(cache.find(a)->fitness == 1.5);
  CHECK(cache.find(a)->physics_steps == 7);
  SECTION("a key with the same hash but other bytes misses") {
    b.hash = a.hash;
    CHECK(cache.find(b) == nullptr);
  }
  SECTION("an entry unused for a generation is dropped") {
    cache.insert(b, result_with(2.5));
    cache.begin_generation();
    CHECK(cache.size() == 2);
    CHECK(cache.find(b) != nullptr);  // used in this generation
    cache.begin_generation();
    CHECK(cache.size() == 1);
    CHECK(cache.find(a) == nullptr);
    CHECK(cache.find(b)->fitness == 2.5);
  }
}

TEST_CASE("the fitness cache survives its checkpoint text exactly") {
  const MorphologyParameters body{{"leg_extension", 0.0}};
  const EvaluationKey a = evaluation_key(body, some_genome(1));
  FitnessCache cache(42);
  const double fitness = 0.1 + 0.2;  // not a short decimal
  cache.insert(a, result_with(fitness));
  const nlohmann::json saved = nlohmann::json::parse(cache.to_json().dump());
  FitnessCache restored = FitnessCache::from_json(saved, 42);
  REQUIRE(restored.find(a) != nullptr);
  CHECK(restored.find(a)->fitness == fitness);
  CHECK(restored.to_json() == cache.to_json());
  // Results of other settings are not restored.
  CHECK(FitnessCache::from_json(saved, 43).size() == 0);
  nlohmann::json broken = saved;
  broken["entries"][0]["key"] = "abc";
  try {
    FitnessCache::from_json(broken, 42, "checkpoint.json", "/fitness_cache");
    FAIL("a malformed key was accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "checkpoint.json: /fitness_cache/entries/0/key: expected an even number of hex digits");
  }
}

TEST_CASE("a generation's results are the same with and without the cache") {
  const ExperimentConfig config = test_experiment("tiny.json");
  Evaluator evaluator(config, build_plugins());
  const MorphologyParameters body = evaluator.morphology_at(3);
  const RobotInstance robot = evaluator.robot_for(body);
  const neat::Population population(config.neat, 2, static_cast<int>(robot.controlled.size()), 9);
  const std::vector<neat::Genome> genomes{population.genomes()[0], population.genomes()[1],
                                          population.genomes()[0]};
  int reused = -1;
  const auto plain = evaluate_generation(evaluator, genomes, body, robot, nullptr, reused);
  CHECK(reused == 0);
  FitnessCache cache(1);
  const auto first = evaluate_generation(evaluator, genomes, body, robot, &cache, reused);
  CHECK(reused == 1);  // the third genome is the first one again
  const auto second = evaluate_generation(evaluator, genomes, body, robot, &cache, reused);
  CHECK(reused == 3);
  for (std::size_t i = 0; i < genomes.size(); ++i) {
    CHECK(first[i].fitness == plain[i].fitness);
    CHECK(second[i].fitness == plain[i].fitness);
    CHECK(second[i].physics_steps == plain[i].physics_steps);
  }
}

TEST_CASE("runs with and without fitness reuse give identical results") {
  const ExperimentConfig config = test_experiment("tiny.json");
  const fs::path with = fresh_folder("reuse-on");
  const fs::path without = fresh_folder("reuse-off");
  run_experiment(config, build_plugins(), quiet(with, 2, true));
  run_experiment(config, build_plugins(), quiet(without, 1, false));
  CHECK(read_text(with / "summary.csv") == read_text(without / "summary.csv"));
  long reused = 0;
  for (const char* run : {"run-01", "run-02"}) {
    CHECK(without_reuse_and_wall(with / run / "generations.csv") ==
          without_reuse_and_wall(without / run / "generations.csv"));
    CHECK(read_text(with / run / "champion.json") == read_text(without / run / "champion.json"));
    CHECK(reused_total(without / run / "generations.csv") == 0);
    reused += reused_total(with / run / "generations.csv");
  }
  CHECK(reused > 0);  // elites of the constant-body generations
}
