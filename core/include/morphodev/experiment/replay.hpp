#pragma once

/// @file
/// Re-running saved genomes on physics backends: one way to replay a genome (replay()), used to
/// check a champion's recorded fitness (`morphodev evaluate`) and to compare backends on the
/// same genomes (`morphodev compare`).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "morphodev/experiment/evaluator.hpp"
#include "morphodev/experiment/results.hpp"
#include "morphodev/neat/genome.hpp"
#include "morphodev/physics.hpp"
#include "morphodev/plugin_registry.hpp"

namespace morphodev {

/// The physics backends named, for re-running genomes of `config`: the experiment's own
/// backend with its parameters, any other with its defaults.
/// @throws InputError (file "--physics") for an unknown backend or refused parameters.
std::vector<std::shared_ptr<PhysicsBackend>> replay_backends(const ExperimentConfig& config,
                                                             const std::vector<std::string>& names,
                                                             const PluginRegistry& plugins);

/// One genome re-run on one backend.
struct Replay {
  /// The evaluation's outcome.
  EvaluationResult result;
  /// Wall-clock milliseconds it took.
  double wall_ms = 0.0;
  /// CPU milliseconds of this process while it ran.
  double cpu_ms = 0.0;
};

/// Re-runs a genome on a robot with a backend under the evaluator's experiment (its
/// controller, evaluation and fitness), timed.
Replay replay(const Evaluator& evaluator, const PhysicsBackend& physics, const neat::Genome& genome,
              const RobotInstance& robot, EvaluationObserver* observer = nullptr);

/// The champion files a source names, and the results folder whose experiment they belong to.
struct ChampionSources {
  /// The experiment's results folder (its experiment.json is the default experiment).
  std::filesystem::path experiment_folder;
  /// The champion (or genome) files, in run order.
  std::vector<std::filesystem::path> champion_files;
};

/// The champions of an experiment's results folder (every run-NN/champion.json), of a run
/// folder, or one champion or genome file. `experiment_given`: the caller names the experiment,
/// so a file need not lie inside a results folder.
/// @throws InputError naming the source when it is none of these or holds no champion.
ChampionSources find_champions(const std::filesystem::path& source, bool experiment_given);

/// A champion re-run on each backend.
struct ChampionReplay {
  /// The generation whose morphology it ran on.
  int generation = 0;
  /// One per backend, in the order given.
  std::vector<Replay> replays;
  /// False when the experiment's own backend, at the champion's generation and morphology,
  /// did not give exactly the recorded fitness (only checked for champions of a run).
  bool reproduced = true;
};

/// Re-runs a champion on each backend at the morphology of `generation` (negative: the
/// champion's own generation) with `overrides` set over it; `observer` watches the first
/// backend's evaluation.
ChampionReplay replay_champion(const Evaluator& evaluator, const std::vector<std::string>& names,
                               const std::vector<std::shared_ptr<PhysicsBackend>>& backends,
                               const Champion& champion, int generation,
                               const MorphologyParameters& overrides,
                               EvaluationObserver* observer = nullptr);

/// A genome to compare, with the generation whose morphology it runs on.
struct ReplaySubject {
  /// How it is shown ("random-N" or its file).
  std::string label;
  /// The genome.
  neat::Genome genome;
  /// The generation whose morphology it runs on.
  int generation = 0;
  /// The fitness recorded for it (champions only).
  std::optional<double> recorded_fitness;
};

/// `count` random minimal genomes ("random-1", ...) of the experiment from `seed`, at its last
/// generation's morphology.
std::vector<ReplaySubject> random_subjects(const Evaluator& evaluator, int count,
                                           std::uint64_t seed);

/// A champion as a subject, at its generation, labelled with its file.
ReplaySubject champion_subject(Champion champion);

/// The same genomes on several backends.
struct BackendComparison {
  /// The backends, as given.
  std::vector<std::string> backends;
  /// The genomes compared.
  std::vector<ReplaySubject> subjects;
  /// results[subject][backend].
  std::vector<std::vector<EvaluationResult>> results;
  /// CPU milliseconds per evaluation, per backend.
  std::vector<double> cpu_ms_per_evaluation;
};

/// Runs every subject on every backend (one backend after another).
BackendComparison compare_backends(const Evaluator& evaluator,
                                   const std::vector<std::string>& names,
                                   const std::vector<std::shared_ptr<PhysicsBackend>>& backends,
                                   std::vector<ReplaySubject> subjects);

}  // namespace morphodev
