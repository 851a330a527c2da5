#include <catch2/catch.hpp>

#include "morphodev/experiment/evaluator.hpp"
#include "morphodev/experiment/results.hpp"
#include "morphodev/experiment/runner.hpp"
#include "morphodev/neat/population.hpp"
#include "test_support.hpp"

using namespace morphodev;
using namespace morphodev::testing;
namespace fs = std::filesystem;

namespace {

/// Counts observations and records the largest |target| the controller set.
class TargetRecorder final : public EvaluationObserver {
 public:
  void on_observation(const RobotInstance&, const Observation&) override { ++observations; }
  void on_targets(const std::vector<double>& targets) override {
    ++control_steps;
    for (double target : targets) largest = std::max(largest, std::abs(target));
  }
  int observations = 0;
  int control_steps = 0;
  double largest = 0.0;
};

}  // namespace

TEST_CASE("a champion re-evaluated at its generation gets exactly its recorded fitness") {
  const ExperimentConfig config = test_experiment("tiny.json");
  const fs::path out = fresh_folder("reevaluate");
  RunOptions options;
  options.out = out;
  options.progress = false;
  options.runs = 1;
  run_experiment(config, build_plugins(), options);
  const Champion champion = read_champion(out / "run-01" / "champion.json");
  const ExperimentConfig recorded = load_results_experiment(out, build_plugins());
  const Evaluator evaluator(recorded, build_plugins());
  const EvaluationResult result =
      evaluator.evaluate(champion.genome, evaluator.robot_at(champion.generation));
  CHECK(result.fitness == champion.fitness);
}

TEST_CASE("an evaluation observes every control step and follows the development") {
  const ExperimentConfig config = test_experiment("tiny.json");
  const Evaluator evaluator(config, build_plugins());
  CHECK(evaluator.morphology_at(0).at("leg_extension") == 0.0);
  CHECK(evaluator.morphology_at(1).at("leg_extension") == Approx(0.0375));
  CHECK(evaluator.morphology_at(3).at("leg_extension") == Approx(0.075));
  neat::Population population(config.neat, 2, 8, 3);
  TargetRecorder observer;
  const EvaluationResult result =
      evaluator.evaluate(population.genomes().front(), evaluator.robot_at(0), &observer);
  CHECK(result.sane);
  CHECK(observer.observations == 1 + 5);  // start + 0.5 s / 0.1 s
  CHECK(observer.control_steps == 5);
  CHECK(result.physics_steps == 100);
}

TEST_CASE("with motion_range_scale s no joint target exceeds s times 90 degrees") {
  ExperimentConfig config = test_experiment("tiny.json");
  const Evaluator evaluator(config, build_plugins());
  neat::Population population(config.neat, 2, 8, 9);
  const RobotInstance robot = evaluator.robot_for({{"motion_range_scale", 0.5}});
  for (const TargetRange& range : robot.controlled) {
    CHECK(range.upper <= 0.5 * 1.5707963267948966 + 1e-12);
    CHECK(range.lower >= -0.5 * 1.5707963267948966 - 1e-12);
  }
  double largest = 0.0;
  for (const neat::Genome& genome : population.genomes()) {
    TargetRecorder observer;
    evaluator.evaluate(genome, robot, &observer);
    largest = std::max(largest, observer.largest);
  }
  CHECK(largest <= 0.5 * 1.5707963267948966 + 1e-12);
  CHECK(largest > 0.1);  // the networks do use the range
}
