#pragma once

/// @file
/// Running experiments and suites: runs x generations, results on disk, checkpoints, resume.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "morphodev/experiment/config.hpp"
#include "morphodev/experiment/fitness_cache.hpp"
#include "morphodev/plugin_registry.hpp"

namespace morphodev {

/// Splits an experiment's runs among cooperating processes (for example MPI ranks). Run r
/// (1-based) belongs to process (r - 1) mod size(); the results equal a one-process run's.
class RunCoordinator {
 public:
  virtual ~RunCoordinator() = default;
  /// This process's index, 0 .. size() - 1. Process 0 writes the shared files.
  virtual int rank() const = 0;
  /// Number of processes.
  virtual int size() const = 0;
  /// Waits for every process; returns true when every process passed ok = true.
  virtual bool all_ok(bool ok) = 0;
};

/// How to run, from the command line.
struct RunOptions {
  /// Output folder; empty: the experiment's own `output`.
  std::filesystem::path out;
  /// Worker threads; 0: every core this process may run on (see worker_threads.hpp).
  int threads = 0;
  /// Overrides the experiment's number of runs.
  std::optional<int> runs;
  /// Runs only this run (1-based), for job arrays.
  std::optional<int> only_run;
  /// Continues from the checkpoints in an existing output folder.
  bool resume = false;
  /// With resume: repairs damaged run folders first (the previous checkpoint replaces a damaged
  /// one; generations.csv and champion.json are rewritten from the checkpoint).
  bool recover = false;
  /// Deletes an existing output folder first.
  bool force = false;
  /// Progress on stderr: a live line on a terminal, plain lines otherwise; false for silence.
  bool progress = true;
  /// Stops every run cleanly after this many new generations, leaving its checkpoint to be
  /// resumed (for batch systems with wall-time limits).
  std::optional<int> stop_after_generations;
  /// Reuses the result of an evaluation already made in the run (same joint targets, same
  /// morphology) instead of simulating it again; results are identical either way.
  bool reuse_fitness = true;
  /// With reuse: generations a result is kept after it was last used (FitnessCache). Results
  /// are identical for any value; more keeps more results in memory and in the checkpoint.
  int reuse_generations = FitnessCache::kGenerationsKept;
  /// Runs several runs at once, one per free thread, each generation's evaluations spread too
  /// (no core waits at a generation's end); false: one run after another. Same results.
  bool concurrent_runs = true;
  /// Wall-clock seconds one evaluation may take before the process ends as hung (exit code 3);
  /// 0: no limit.
  double evaluation_limit = 0.0;
  /// Cooperating processes, or nullptr for a single process.
  RunCoordinator* coordinator = nullptr;
};

/// The outcome of one run, as in summary.csv.
struct RunSummary {
  /// 1-based run number.
  int run = 0;
  /// The run's seed.
  std::uint64_t seed = 0;
  /// Best fitness of the last generation.
  double final_best = 0.0;
  /// Best fitness of any generation.
  double best_ever = 0.0;
  /// Generation where best_ever was found.
  int generation_of_best_ever = 0;
};

/// The outcome of one experiment.
struct ExperimentSummary {
  /// The experiment's name.
  std::string name;
  /// Its output folder.
  std::filesystem::path out;
  /// Completed runs, by run number.
  std::vector<RunSummary> runs;
};

/// The seed of run number `run` (1-based) of the experiment named `experiment` with seed
/// `seed`: derive_seed(derive_seed(seed, fnv1a64(experiment)), run). Conditions of one suite
/// (same seed, other names) get independent seeds; the same condition on another physics
/// backend (same name) gets the same ones.
std::uint64_t run_seed(std::uint64_t seed, const std::string& experiment, int run);

/// Runs an experiment (every run, or the chosen one) into its output folder.
/// @throws InputError when the output folder exists without resume/force, or resume meets a
/// different experiment.
ExperimentSummary run_experiment(const ExperimentConfig& config, const PluginRegistry& plugins,
                                 const RunOptions& options);

/// Runs every experiment of a suite into <out>/<experiment name>.
std::vector<ExperimentSummary> run_suite(const SuiteConfig& suite, const PluginRegistry& plugins,
                                         const RunOptions& options);

/// A short table of final-generation best fitness per experiment (median, quartiles, runs).
std::string final_fitness_table(const std::vector<ExperimentSummary>& experiments);

}  // namespace morphodev
