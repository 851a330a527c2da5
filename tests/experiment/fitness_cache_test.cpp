#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>

#include "morphodev/errors.hpp"
#include "morphodev/experiment/fitness_cache.hpp"
#include "morphodev/experiment/runner.hpp"
#include "morphodev/neat/network.hpp"
#include "morphodev/neat/population.hpp"
#include "test_support.hpp"

using namespace morphodev;
using namespace morphodev::testing;
namespace fs = std::filesystem;

namespace {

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

/// The tiny experiment's evaluator, its body at generation 3 and a first population.
struct TinyGeneration {
  ExperimentConfig config = test_experiment("tiny.json");
  Evaluator evaluator{config, build_plugins()};
  MorphologyParameters body = evaluator.morphology_at(3);
  RobotInstance robot = evaluator.robot_for(body);
  neat::Population population{config.neat, 2, static_cast<int>(robot.controlled.size()), 9};
};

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

TEST_CASE("the evaluation key follows the targets and the morphology") {
  const std::vector<double> targets{0.25, -0.5, 1.0 / 3.0, 0.0};
  const MorphologyParameters body{{"leg_extension", 0.05}};
  const EvaluationKey key = evaluation_key(body, targets);
  CHECK(evaluation_key(body, targets) == key);
  CHECK(evaluation_key(body, targets).hash == key.hash);
  // One target one bit away is another simulation.
  std::vector<double> nudged = targets;
  nudged[2] = std::nextafter(nudged[2], 1.0);
  CHECK_FALSE(evaluation_key(body, nudged) == key);
  // So is a sequence one step shorter.
  CHECK_FALSE(evaluation_key(body, std::vector<double>(targets.begin(), targets.end() - 1)) == key);
  // Another body is another evaluation.
  CHECK_FALSE(evaluation_key({{"leg_extension", 0.06}}, targets) == key);
  CHECK_FALSE(evaluation_key({}, targets) == key);
}

TEST_CASE("the key is the network's targets: genomes that set the same targets share it") {
  const TinyGeneration tiny;
  const auto& [config, evaluator, body, robot, population] = tiny;
  const neat::Genome& genome = population.genomes()[0];
  const EvaluationKey key = evaluation_key(body, evaluator.control_targets(genome, robot));
  // A hidden neuron fed by an input but feeding nothing is one neuron and one expressed link
  // more in the network, not another simulation.
  neat::Genome dead_end = genome;
  neat::NeuronGene hidden;
  hidden.id = 1000;
  hidden.type = neat::NeuronType::hidden;
  dead_end.add_neuron(hidden);
  neat::LinkGene link;
  link.innovation = 1000;
  link.from = genome.neurons()[0].id;
  link.to = hidden.id;
  link.weight = 0.7;
  dead_end.add_link(link);
  REQUIRE(neat::Network(dead_end, false).num_neurons() == neat::Network(genome, false).num_neurons() + 1);
  REQUIRE(neat::Network(dead_end, false).num_links() == neat::Network(genome, false).num_links() + 1);
  CHECK(evaluation_key(body, evaluator.control_targets(dead_end, robot)) == key);
  // Another weight of an expressed link moves the targets.
  const neat::Genome heavier = with_link_weight(genome, 0, genome.links()[0].weight + 0.25, true);
  CHECK_FALSE(evaluation_key(body, evaluator.control_targets(heavier, robot)) == key);
}

TEST_CASE("control_targets are the targets an evaluation sets") {
  const TinyGeneration tiny;
  const auto& [config, evaluator, body, robot, population] = tiny;
  struct Recorder : EvaluationObserver {
    std::vector<double> targets;
    void on_observation(const RobotInstance&, const Observation&) override {}
    void on_targets(const std::vector<double>& t) override {
      targets.insert(targets.end(), t.begin(), t.end());
    }
  } recorder;
  evaluator.evaluate(population.genomes()[1], robot, &recorder);
  const std::vector<double> targets = evaluator.control_targets(population.genomes()[1], robot);
  const auto steps = std::lround(config.evaluation.duration / config.controller.control_period);
  CHECK(targets.size() == robot.controlled.size() * static_cast<std::size_t>(steps));
  CHECK(targets == recorder.targets);
}

TEST_CASE("the fitness cache compares bytes on a hit and keeps only recent entries") {
  const MorphologyParameters body{{"leg_extension", 0.0}};
  const EvaluationKey a = evaluation_key(body, {0.1, 0.2});
  EvaluationKey b = evaluation_key(body, {0.1, 0.3});
  FitnessCache cache(42, 1);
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

TEST_CASE("the fitness cache keeps an entry for as many generations as it is told") {
  const MorphologyParameters body{{"leg_extension", 0.0}};
  const EvaluationKey a = evaluation_key(body, {0.1, 0.2});
  const EvaluationKey b = evaluation_key(body, {0.1, 0.3});
  FitnessCache cache(42, 3);
  cache.insert(a, result_with(1.5));
  cache.insert(b, result_with(2.5));
  for (int generation = 0; generation < 3; ++generation) cache.begin_generation();
  CHECK(cache.size() == 2);  // unused for two generations, begun a third
  REQUIRE(cache.find(b) != nullptr);  // used again: kept three more generations
  cache.begin_generation();
  CHECK(cache.size() == 1);
  CHECK(cache.find(a) == nullptr);
  cache.begin_generation();
  cache.begin_generation();
  CHECK(cache.find(b)->fitness == 2.5);
  // What a checkpoint restores goes on ageing from where it was.
  FitnessCache restored =
      FitnessCache::from_json(nlohmann::json::parse(cache.to_json().dump()), 42, "", "", 3);
  for (int generation = 0; generation < 3; ++generation) restored.begin_generation();
  CHECK(restored.size() == 1);
  restored.begin_generation();
  CHECK(restored.size() == 0);
}

TEST_CASE("the fitness cache survives its checkpoint text exactly") {
  const MorphologyParameters body{{"leg_extension", 0.0}};
  const EvaluationKey a = evaluation_key(body, {0.1, 0.2});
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
  const TinyGeneration tiny;
  const auto& [config, evaluator, body, robot, population] = tiny;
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

TEST_CASE("the reuse window changes what is simulated, not the results") {
  const ExperimentConfig config = test_experiment("tiny.json");
  const fs::path narrow = fresh_folder("reuse-window-1");
  const fs::path wide = fresh_folder("reuse-window-20");
  RunOptions one = quiet(narrow, 2, true);
  one.reuse_generations = 1;
  RunOptions twenty = quiet(wide, 1, true);
  twenty.reuse_generations = 20;
  run_experiment(config, build_plugins(), one);
  run_experiment(config, build_plugins(), twenty);
  CHECK(read_text(narrow / "summary.csv") == read_text(wide / "summary.csv"));
  for (const char* run : {"run-01", "run-02"}) {
    CHECK(without_reuse_and_wall(narrow / run / "generations.csv") ==
          without_reuse_and_wall(wide / run / "generations.csv"));
    CHECK(reused_total(narrow / run / "generations.csv") <=
          reused_total(wide / run / "generations.csv"));
  }
}
