#include <catch2/catch.hpp>

#include "morphodev/errors.hpp"
#include "morphodev/experiment/evaluator.hpp"
#include "morphodev/experiment/results.hpp"
#include "morphodev/experiment/robustness.hpp"
#include "morphodev/experiment/runner.hpp"
#include "test_support.hpp"

using namespace morphodev;
using namespace morphodev::testing;
namespace fs = std::filesystem;

namespace {

/// A suite-like folder holding one finished run of tiny.json as its condition "tiny".
fs::path tiny_suite(const std::string& name) {
  const fs::path suite = fresh_folder(name);
  RunOptions options;
  options.out = suite / "tiny";
  options.progress = false;
  options.runs = 1;
  run_experiment(test_experiment("tiny.json"), build_plugins(), options);
  return suite;
}

}  // namespace

TEST_CASE("robustness perturbs the final legs by a fraction of their length, then the range") {
  const ExperimentConfig config = test_experiment("tiny.json");
  const Evaluator evaluator(config, build_plugins());
  MorphologyParameters final_morphology = config.robot->defaults();
  for (const auto& [name, value] : evaluator.morphology_at(config.generations)) {
    final_morphology[name] = value;
  }
  REQUIRE(final_morphology.at("leg_extension") == Approx(0.075));
  RobustnessOptions options;
  options.amounts = {-0.10, 0.10};
  const std::vector<Perturbation> perturbations =
      robustness_perturbations(final_morphology, options);
  REQUIRE(perturbations.size() == 5);
  CHECK(perturbations[0].kind == "none");
  CHECK(perturbations[0].morphology == final_morphology);
  CHECK(perturbations[1].kind == "leg_length");
  CHECK(perturbations[1].amount == -0.10);
  // 10 cm of leg above the extension: 0.075 - 0.1 (0.10 + 0.075).
  CHECK(perturbations[1].morphology.at("leg_extension") == Approx(0.0575));
  CHECK(perturbations[1].morphology.at("motion_range_scale") ==
        final_morphology.at("motion_range_scale"));
  CHECK(perturbations[2].kind == "motion_range");
  CHECK(perturbations[2].morphology.at("motion_range_scale") == Approx(0.9));
  CHECK(perturbations[2].morphology.at("leg_extension") == Approx(0.075));
  CHECK(perturbations[3].morphology.at("leg_extension") == Approx(0.0925));
  CHECK(perturbations[4].morphology.at("motion_range_scale") == Approx(1.1));
  // The quadruped's ranges admit every perturbation of the study.
  for (const Perturbation& p : perturbations) CHECK_NOTHROW(evaluator.robot_for(p.morphology));
}

TEST_CASE("robustness finds the chosen conditions of a suite and says which are missing") {
  const fs::path suite = tiny_suite("robustness-find");
  std::vector<std::string> missing;
  const std::vector<fs::path> found = robustness_experiments(suite, {"absent", "tiny"}, &missing);
  REQUIRE(found.size() == 1);
  CHECK(found[0].filename() == "tiny");
  CHECK(missing == std::vector<std::string>{"absent"});
  // An experiment's own folder is taken whatever the conditions.
  CHECK(robustness_experiments(suite / "tiny", {"nodev"}, nullptr) == found);
  try {
    robustness_experiments(suite, {"absent"}, nullptr);
    FAIL("expected an InputError");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          suite.string() + ": /: no results of the chosen conditions found here");
  }
}

TEST_CASE("robustness re-runs each champion unperturbed first and normalises by that fitness") {
  const fs::path experiment = tiny_suite("robustness-study") / "tiny";
  RobustnessOptions options;
  options.amounts = {0.05};
  std::vector<std::string> notices;
  const RobustnessStudy study =
      run_robustness({experiment}, options, build_plugins(),
                     [&](const std::string& notice) { notices.push_back(notice); });
  CHECK(notices.empty());  // the robot file is the one recorded
  REQUIRE(study.champions == 1);
  REQUIRE(study.rows.size() == 3);
  const Champion champion = read_champion(experiment / "run-01" / "champion.json");
  const ExperimentConfig config = load_results_experiment(experiment, build_plugins());
  const Evaluator evaluator(config, build_plugins());
  const RobustnessRow& none = study.rows[0];
  CHECK(none.condition == "tiny");
  CHECK(none.run == 1);
  CHECK(none.perturbation == "none");
  CHECK(none.fitness ==
        evaluator.evaluate(champion.genome, evaluator.robot_at(config.generations)).fitness);
  CHECK(none.normalised == (none.fitness != 0.0 ? 1.0 : 0.0));
  for (const RobustnessRow& row : study.rows) {
    if (none.fitness != 0.0) CHECK(row.normalised == row.fitness / none.fitness);
  }
  CHECK(study.rows[1].perturbation == "leg_length");
  CHECK(study.rows[2].perturbation == "motion_range");
  const std::string csv = robustness_csv(study.rows);
  CHECK(csv.rfind("condition,run,perturbation,amount,fitness,normalised\ntiny,1,none,0,", 0) == 0);
  CHECK(std::count(csv.begin(), csv.end(), '\n') == 4);
}
