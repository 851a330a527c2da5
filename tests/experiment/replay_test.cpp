#include <catch2/catch.hpp>

#include "morphodev/errors.hpp"
#include "morphodev/experiment/replay.hpp"
#include "morphodev/experiment/runner.hpp"
#include "test_support.hpp"

using namespace morphodev;
using namespace morphodev::testing;
namespace fs = std::filesystem;

namespace {

std::string message_of(const std::function<void()>& action) {
  try {
    action();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("replay finds the champions of a results folder, a run folder or a file") {
  const fs::path out = tiny_run("replay-1");
  const ChampionSources all = find_champions(out, false);
  CHECK(all.experiment_folder == out);
  CHECK(all.champion_files == std::vector<fs::path>{out / "run-01" / "champion.json"});
  const ChampionSources run = find_champions(out / "run-01", false);
  CHECK(run.experiment_folder == out);
  CHECK(run.champion_files == all.champion_files);
  const fs::path loose = fresh_folder("replay-loose") / "champion.json";
  fs::copy_file(out / "run-01" / "champion.json", loose);
  CHECK(message_of([&] { find_champions(loose, false); }) ==
        loose.string() +
            ": /: not inside a results folder: name the experiment to evaluate it "
            "under with --experiment FILE");
  CHECK(find_champions(loose, true).champion_files == std::vector<fs::path>{loose});
  CHECK(message_of([&] { find_champions(out / "nothing", false); }) ==
        (out / "nothing").string() +
            ": /: expected a results folder, a run folder or a champion/genome file");
}

TEST_CASE("a replayed champion reproduces its recorded fitness, and a wrong record is caught") {
  const fs::path out = tiny_run("replay-2");
  const ExperimentConfig config = load_results_experiment(out, build_plugins());
  const Evaluator evaluator(config, build_plugins());
  const std::vector<std::string> names{config.physics.plugin};
  const auto backends = replay_backends(config, names, build_plugins());
  Champion champion = read_champion(out / "run-01" / "champion.json");
  ChampionReplay done = replay_champion(evaluator, names, backends, champion, -1, {});
  CHECK(done.generation == champion.generation);
  REQUIRE(done.replays.size() == 1);
  CHECK(done.replays[0].result.fitness == champion.fitness);
  CHECK(done.reproduced);
  // At another generation's morphology the record is not checked.
  done = replay_champion(evaluator, names, backends, champion, 0, {});
  CHECK(done.generation == 0);
  CHECK(done.replays[0].result.fitness ==
        evaluator.evaluate(champion.genome, evaluator.robot_at(0)).fitness);
  CHECK(done.reproduced);
  // An override of the morphology is applied.
  done = replay_champion(evaluator, names, backends, champion, -1, {{"motion_range_scale", 0.5}});
  MorphologyParameters halved = evaluator.morphology_at(champion.generation);
  halved["motion_range_scale"] = 0.5;
  CHECK(done.replays[0].result.fitness ==
        evaluator.evaluate(champion.genome, evaluator.robot_for(halved)).fitness);
  champion.fitness += 1.0;
  CHECK_FALSE(replay_champion(evaluator, names, backends, champion, -1, {}).reproduced);
}

TEST_CASE("a backend comparison runs every genome on every backend at its generation") {
  const fs::path out = tiny_run("replay-3");
  const ExperimentConfig config = load_results_experiment(out, build_plugins());
  const Evaluator evaluator(config, build_plugins());
  const std::vector<std::string> names{"physics.simbody", "physics.ode"};
  const auto backends = replay_backends(config, names, build_plugins());
  std::vector<ReplaySubject> subjects = random_subjects(evaluator, 2, 5);
  REQUIRE(subjects.size() == 2);
  CHECK(subjects[0].label == "random-1");
  CHECK(subjects[1].generation == config.generations);
  CHECK_FALSE(subjects[0].recorded_fitness);
  CHECK(random_subjects(evaluator, 2, 5)[1].genome.to_json() == subjects[1].genome.to_json());
  CHECK(random_subjects(evaluator, 2, 6)[1].genome.to_json() != subjects[1].genome.to_json());
  const Champion champion = read_champion(out / "run-01" / "champion.json");
  subjects.push_back(champion_subject(champion));
  const BackendComparison comparison = compare_backends(evaluator, names, backends, subjects);
  CHECK(comparison.backends == names);
  REQUIRE(comparison.subjects.size() == 3);
  CHECK(comparison.subjects[2].label == (out / "run-01" / "champion.json").string());
  CHECK(comparison.subjects[2].recorded_fitness == champion.fitness);
  CHECK(comparison.cpu_ms_per_evaluation.size() == 2);
  REQUIRE(comparison.results.size() == 3);
  for (size_t s = 0; s < 3; ++s) {
    REQUIRE(comparison.results[s].size() == 2);
    // ODE is the experiment's backend: the same as the evaluator's own evaluation.
    CHECK(
        comparison.results[s][1].fitness ==
        evaluator.evaluate(subjects[s].genome, evaluator.robot_at(subjects[s].generation)).fitness);
  }
  CHECK(comparison.results[2][1].fitness == champion.fitness);
  CHECK(message_of([&] {
          replay_backends(config, {"physics.none"}, build_plugins());
        }).rfind("--physics: ", 0) == 0);
}
