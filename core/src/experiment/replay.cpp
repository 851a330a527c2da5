#include "morphodev/experiment/replay.hpp"

#include <chrono>
#include <ctime>
#include <utility>

#include "morphodev/errors.hpp"
#include "morphodev/experiment/result_files.hpp"
#include "morphodev/neat/innovation_database.hpp"
#include "morphodev/neat/rng.hpp"

namespace morphodev {

namespace fs = std::filesystem;
using result_files::kChampionFile;

std::vector<std::shared_ptr<PhysicsBackend>> replay_backends(const ExperimentConfig& config,
                                                             const std::vector<std::string>& names,
                                                             const PluginRegistry& plugins) {
  std::vector<std::shared_ptr<PhysicsBackend>> backends;
  for (const std::string& name : names) {
    const nlohmann::json params =
        name == config.physics.plugin ? config.physics.params : nlohmann::json::object();
    const nlohmann::json resolved =
        plugins.resolve_parameters(PluginKind::kPhysics, name, params, "--physics", "/physics");
    backends.push_back(plugins.create<PhysicsBackend>(name, resolved));
  }
  return backends;
}

Replay replay(const Evaluator& evaluator, const PhysicsBackend& physics, const neat::Genome& genome,
              const RobotInstance& robot, EvaluationObserver* observer) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  Replay done;
  done.result = evaluator.evaluate_with(physics, genome, robot, observer);
  done.cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  done.wall_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall_start)
          .count();
  return done;
}

ChampionSources find_champions(const fs::path& source, bool experiment_given) {
  ChampionSources sources;
  if (fs::is_directory(source) && is_experiment_results(source)) {
    sources.experiment_folder = source;
    for (const fs::path& run : run_folders(source)) {
      if (fs::exists(run / kChampionFile)) sources.champion_files.push_back(run / kChampionFile);
    }
  } else if (fs::is_directory(source) && fs::exists(source / kChampionFile)) {
    sources.experiment_folder = source.parent_path();
    sources.champion_files.push_back(source / kChampionFile);
  } else if (fs::is_regular_file(source)) {
    sources.experiment_folder = source.parent_path().parent_path();
    sources.champion_files.push_back(source);
    if (!experiment_given && !is_experiment_results(sources.experiment_folder)) {
      throw InputError(source.string(), "",
                       "not inside a results folder: name the experiment to evaluate it under "
                       "with --experiment FILE");
    }
  } else {
    throw InputError(source.string(), "",
                     "expected a results folder, a run folder or a champion/genome file");
  }
  if (sources.champion_files.empty()) {
    throw InputError(source.string(), "", "no champion.json found");
  }
  return sources;
}

ChampionReplay replay_champion(const Evaluator& evaluator, const std::vector<std::string>& names,
                               const std::vector<std::shared_ptr<PhysicsBackend>>& backends,
                               const Champion& champion, int generation,
                               const MorphologyParameters& overrides,
                               EvaluationObserver* observer) {
  ChampionReplay done;
  done.generation = generation >= 0 ? generation : champion.generation;
  MorphologyParameters morphology = evaluator.morphology_at(done.generation);
  for (const auto& [name, value] : overrides) morphology[name] = value;
  const RobotInstance robot = evaluator.robot_for(morphology);
  const bool as_recorded = generation < 0 && overrides.empty() && champion.run > 0;
  for (size_t i = 0; i < backends.size(); ++i) {
    done.replays.push_back(
        replay(evaluator, *backends[i], champion.genome, robot, i == 0 ? observer : nullptr));
    if (as_recorded && names[i] == evaluator.config().physics.plugin &&
        done.replays.back().result.fitness != champion.fitness) {
      done.reproduced = false;
    }
  }
  return done;
}

std::vector<ReplaySubject> random_subjects(const Evaluator& evaluator, int count,
                                           std::uint64_t seed) {
  const ExperimentConfig& config = evaluator.config();
  std::vector<ReplaySubject> subjects;
  neat::InnovationDatabase innovations;
  neat::Rng rng(seed);
  const int outputs = static_cast<int>(evaluator.robot_at(config.generations).controlled.size());
  for (int g = 0; g < count; ++g) {
    subjects.push_back(
        ReplaySubject{"random-" + std::to_string(g + 1),
                      neat::Genome::minimal(2, outputs, config.neat, innovations, rng),
                      config.generations, std::nullopt});
  }
  return subjects;
}

ReplaySubject champion_subject(Champion champion) {
  return ReplaySubject{champion.file.string(), std::move(champion.genome), champion.generation,
                       champion.fitness};
}

BackendComparison compare_backends(const Evaluator& evaluator,
                                   const std::vector<std::string>& names,
                                   const std::vector<std::shared_ptr<PhysicsBackend>>& backends,
                                   std::vector<ReplaySubject> subjects) {
  BackendComparison comparison;
  comparison.backends = names;
  comparison.results.resize(subjects.size());
  comparison.cpu_ms_per_evaluation.assign(backends.size(), 0.0);
  for (size_t b = 0; b < backends.size(); ++b) {
    for (size_t s = 0; s < subjects.size(); ++s) {
      const RobotInstance robot = evaluator.robot_at(subjects[s].generation);
      const Replay done = replay(evaluator, *backends[b], subjects[s].genome, robot);
      comparison.results[s].push_back(done.result);
      comparison.cpu_ms_per_evaluation[b] += done.cpu_ms;
    }
    if (!subjects.empty()) {
      comparison.cpu_ms_per_evaluation[b] /= static_cast<double>(subjects.size());
    }
  }
  comparison.subjects = std::move(subjects);
  return comparison;
}

}  // namespace morphodev
