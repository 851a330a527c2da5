#include "morphodev/experiment/runner.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <thread>

#include <tbb/global_control.h>
#include <tbb/blocked_range.h>
#include <tbb/partitioner.h>

#include "morphodev/experiment/evaluator.hpp"
#include "morphodev/experiment/fitness_cache.hpp"
#include "morphodev/experiment/output_lock.hpp"
#include "morphodev/experiment/result_files.hpp"
#include "morphodev/experiment/results.hpp"
#include "morphodev/experiment/stop_request.hpp"
#include "morphodev/experiment/worker_threads.hpp"
#include "morphodev/io/atomic_file.hpp"
#include "morphodev/io/json_file.hpp"
#include "morphodev/io/number_text.hpp"
#include "morphodev/neat/population.hpp"
#include "morphodev/neat/quantile.hpp"
#include "morphodev/neat/seeds.hpp"
#include "morphodev/parallel_for.hpp"
#include "morphodev/version.hpp"
#include "progress.hpp"
#include "run_files.hpp"

namespace morphodev {

namespace fs = std::filesystem;

namespace {

using result_files::kCheckpointFile;
using result_files::run_folder_name;

/// The resolved experiment as written to OUT/experiment.json.
nlohmann::json resolved_experiment(const ExperimentConfig& config, const PluginRegistry& plugins) {
  nlohmann::json resolved = config.to_json();
  for (const char* key : {"physics", "development", "fitness"}) {
    const PluginInfo* info = plugins.find(resolved[key]["plugin"].get<std::string>());
    if (info != nullptr) resolved[key]["version"] = info->version;
  }
  resolved["morphodev_version"] = kVersion;
  return resolved;
}

void write_summary_csv(const fs::path& file, const std::vector<RunSummary>& runs) {
  std::vector<std::string> rows;
  for (const RunSummary& run : runs) rows.push_back(result_files::summary_row(run));
  write_file_atomically(file, result_files::csv_text(result_files::summary_columns(), rows));
}

RunSummary summary_of(const neat::Population& population, int run, std::uint64_t seed,
                      double final_best) {
  return RunSummary{run, seed, final_best, population.best_ever_fitness(),
                    population.best_ever_generation()};
}

class RunRunner {
 public:
  RunRunner(const ExperimentConfig& config, const Evaluator& evaluator, const fs::path& out,
            Progress& progress, std::optional<int> stop_after, std::optional<std::uint64_t> cache,
            int cache_generations)
      : config_(config), evaluator_(evaluator), out_(out), progress_(progress),
        stop_after_(stop_after), cache_(cache), cache_generations_(cache_generations) {}

  /// Runs (or resumes, or finds finished) one run; returns its summary, or nothing when it
  /// stopped early (stop_after).
  std::optional<RunSummary> run(int run, int runs) {
    const std::uint64_t seed = run_seed(config_.seed, config_.name, run);
    detail::RunFolderWriter files(out_ / run_folder_name(run), *config_.robot, run, seed);
    std::unique_ptr<neat::Population> population;
    std::optional<FitnessCache> cache;
    if (cache_) cache.emplace(*cache_, cache_generations_);
    if (const std::optional<result_files::Checkpoint> resumed = files.resume()) {
      population =
          std::make_unique<neat::Population>(neat::Population::restore(resumed->population));
      if (cache && resumed->fitness_cache) {
        cache = FitnessCache::from_json(*resumed->fitness_cache, *cache_,
                                        (out_ / run_folder_name(run) / kCheckpointFile).string(),
                                        "/fitness_cache", cache_generations_);
      }
    } else {
      population = std::make_unique<neat::Population>(
          config_.neat, 2, static_cast<int>(config_.robot->resolve({}).controlled.size()), seed);
    }
    RunPace pace;
    int generations_done = 0;
    while (population->generation() < config_.generations) {
      if (stop_after_ && generations_done >= *stop_after_) return std::nullopt;
      if (stop_requested()) return std::nullopt;
      ++generations_done;
      const auto generation_start = std::chrono::steady_clock::now();
      const int generation = population->generation();
      const MorphologyParameters morphology = evaluator_.morphology_at(generation);
      const RobotInstance robot = evaluator_.robot_for(morphology);
      const std::vector<neat::Genome>& genomes = population->genomes();
      int reused = 0;
      const std::vector<EvaluationResult> results = evaluate_generation(
          evaluator_, genomes, morphology, robot, cache ? &*cache : nullptr, reused);
      int failed = 0;
      for (size_t i = 0; i < results.size(); ++i) {
        population->set_fitness(i, results[i].fitness);
        failed += results[i].sane ? 0 : 1;
      }
      const int best_before = population->best_ever_generation();
      const double best_fitness_before = population->best_ever_fitness();
      files.add_species(*population);
      const neat::GenerationStats stats = population->epoch();
      pace.add(static_cast<int>(results.size()));
      const double wall =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - generation_start)
              .count();
      const bool champion_changed = generation == 0 ||
                                    population->best_ever_generation() != best_before ||
                                    population->best_ever_fitness() != best_fitness_before;
      files.add_generation(stats, morphology, failed, reused, wall, *population, champion_changed,
                           cache ? std::optional<nlohmann::json>(cache->to_json()) : std::nullopt);
      const double evaluations_left = static_cast<double>(genomes.size()) *
                                      ((config_.generations - population->generation()) +
                                       static_cast<double>(runs - run) * config_.generations);
      progress_.generation(config_.name, run, runs, population->generation(), config_.generations,
                           population->best_ever_fitness(), pace.rate(),
                           pace.seconds_left(evaluations_left));
    }
    return summary_of(*population, run, seed, files.final_best());
  }

 private:
  const ExperimentConfig& config_;
  const Evaluator& evaluator_;
  fs::path out_;
  Progress& progress_;
  std::optional<int> stop_after_;
  std::optional<std::uint64_t> cache_;  // the evaluation context when reusing results
  int cache_generations_;
};

/// Refuses to resume when a run folder is damaged (or repairs it with --recover); touches
/// nothing when it refuses.
void check_run_folders(const fs::path& out, const ExperimentConfig& config, bool recover) {
  std::vector<Problem> problems;
  for (int run = 1; run <= config.runs; ++run) {
    const fs::path folder = out / run_folder_name(run);
    if (!fs::is_directory(folder)) continue;
    const detail::RunIdentity identity{run, run_seed(config.seed, config.name, run),
                                        config.generations};
    if (recover) {
      for (const std::string& action : detail::recover_run_folder(folder, identity, *config.robot)) {
        std::fprintf(stderr, "morphodev: recover: %s\n", action.c_str());
      }
    }
    const std::vector<Problem> found = detail::check_run_folder(folder, identity);
    problems.insert(problems.end(), found.begin(), found.end());
  }
  if (!problems.empty()) throw InputError(problems);
}

/// The experiment.json of earlier results as this version writes it: a file made before a
/// parameter existed lacks its key, and reading it fills the default (what that version did).
/// Returns the file unchanged when it cannot be read so.
nlohmann::json as_written_now(const fs::path& out, const nlohmann::json& previous,
                              const PluginRegistry& plugins) {
  try {
    nlohmann::json upgraded = resolved_experiment(load_results_experiment(out, plugins), plugins);
    if (!previous.contains("robot_model")) upgraded.erase("robot_model");
    return upgraded;
  } catch (const InputError&) {
    return previous;
  }
}

void prepare_output(const fs::path& out, const nlohmann::json& resolved, const RunOptions& options,
                    const ExperimentConfig& config, const PluginRegistry& plugins) {
  const fs::path experiment_file = out / result_files::kExperimentFile;
  bool exists = false;  // the lock file alone does not count
  if (fs::is_directory(out)) {
    for (const fs::directory_entry& entry : fs::directory_iterator(out)) {
      if (entry.path().filename() != OutputLock::kFileName) exists = true;
    }
  }
  if (exists && options.force) {
    for (const fs::directory_entry& entry : fs::directory_iterator(out)) {
      if (entry.path().filename() != OutputLock::kFileName) fs::remove_all(entry.path());
    }
  } else if (exists && options.resume) {
    if (!fs::exists(experiment_file)) {
      throw InputError(out.string(), "", "cannot resume: no experiment.json in this folder");
    }
    nlohmann::json previous = read_json_file(experiment_file);
    nlohmann::json current = resolved;
    if (!previous.contains("robot_model")) current.erase("robot_model");  // older results
    if (previous != current) previous = as_written_now(out, previous, plugins);
    if (previous != current) {
      // Name the first difference: a hand edit, or a changed experiment file.
      const nlohmann::json first = nlohmann::json::diff(previous, current).at(0);
      const std::string pointer = first.at("path").get<std::string>();
      const nlohmann::json::json_pointer at(pointer);
      const std::string here = previous.contains(at) ? previous.at(at).dump() : "nothing";
      const std::string given = current.contains(at) ? current.at(at).dump() : "nothing";
      throw InputError(experiment_file.string(), pointer,
                       "cannot resume: the experiment differs from the one that made this "
                       "folder (" + here + " here, " + given +
                           " in the experiment given); use --force to start over or another "
                           "--out");
    }
    check_run_folders(out, config, options.recover);
  } else if (exists) {
    throw InputError(out.string(), "",
                     "output folder exists and is not empty; use --resume to continue it or "
                     "--force to overwrite it");
  }
  fs::create_directories(out);
  write_file_atomically(experiment_file, resolved.dump(2) + "\n");
}

/// Runs work on the processes where `participate` holds; every process then learns whether
/// all succeeded. A failure elsewhere becomes an error here too, so no process waits forever.
template <typename Work>
void synchronised(RunCoordinator* coordinator, bool participate, Work&& work) {
  if (coordinator == nullptr) {
    if (participate) work();
    return;
  }
  std::exception_ptr failure;
  if (participate) {
    try {
      work();
    } catch (...) {
      failure = std::current_exception();
    }
  }
  const bool all_ok = coordinator->all_ok(failure == nullptr);
  if (failure) std::rethrow_exception(failure);
  if (!all_ok) throw std::runtime_error("another process failed; see its message");
}

}  // namespace

std::uint64_t run_seed(std::uint64_t seed, const std::string& experiment, int run) {
  return neat::derive_seed(neat::derive_seed(seed, neat::fnv1a64(experiment)),
                           static_cast<std::uint64_t>(run));
}

namespace {

/// Summaries of every finished run: those just run here, and the others from their checkpoints.
std::vector<RunSummary> collect_finished(const ExperimentConfig& config, const fs::path& out,
                                         const ExperimentSummary& here) {
  std::vector<RunSummary> finished;
  for (int run = 1; run <= config.runs; ++run) {
    const auto local = std::find_if(here.runs.begin(), here.runs.end(),
                                    [run](const RunSummary& r) { return r.run == run; });
    if (local != here.runs.end()) {
      finished.push_back(*local);
      continue;
    }
    const fs::path file = out / run_folder_name(run) / kCheckpointFile;
    if (!fs::exists(file)) continue;
    const result_files::Checkpoint state = result_files::read_checkpoint(file);
    if (state.generation < config.generations) continue;
    finished.push_back(RunSummary{run, run_seed(config.seed, config.name, run), state.final_best,
                                  state.best_ever, state.generation_of_best_ever});
  }
  return finished;
}

}  // namespace

ExperimentSummary run_experiment(const ExperimentConfig& given, const PluginRegistry& plugins,
                                 const RunOptions& options) {
  ExperimentConfig config = given;
  if (options.runs) {
    if (*options.runs < 1) throw InputError("", "--runs", "expected at least 1 run");
    config.runs = *options.runs;
  }
  if (options.only_run && (*options.only_run < 1 || *options.only_run > config.runs)) {
    throw InputError("", "--only-run",
                     "expected a run between 1 and " + std::to_string(config.runs));
  }
  const fs::path out = options.out.empty() ? config.output : options.out;
  const nlohmann::json resolved = resolved_experiment(config, plugins);
  const int rank = options.coordinator ? options.coordinator->rank() : 0;
  const int ranks = options.coordinator ? options.coordinator->size() : 1;
  std::optional<OutputLock> lock;  // rank 0 holds it for the run's life
  synchronised(options.coordinator, rank == 0, [&] {
    lock.emplace(out);
    if (!lock->stale_holder().empty()) {
      std::fprintf(stderr, "morphodev: %s: taking over a stale lock (%s, no longer running)\n",
                   (out / OutputLock::kFileName).string().c_str(), lock->stale_holder().c_str());
    }
    prepare_output(out, resolved, options, config, plugins);
  });

  const WorkerThreads workers(options.threads);
  Evaluator evaluator(config, plugins);
  evaluator.set_time_limit(options.evaluation_limit);
  Progress progress(options.progress && rank == 0);
  std::optional<std::uint64_t> cache_context;
  if (options.reuse_fitness) {
    std::ifstream robot_file(config.robot_file, std::ios::binary);
    const std::string robot_text((std::istreambuf_iterator<char>(robot_file)),
                                 std::istreambuf_iterator<char>());
    cache_context = evaluation_context_hash(resolved, robot_text);
  }
  RunRunner runner(config, evaluator, out, progress, options.stop_after_generations,
                   cache_context, options.reuse_generations);

  auto mine = [&](int run) {
    return (!options.only_run || run == *options.only_run) && (run - 1) % ranks == rank;
  };
  ExperimentSummary summary{config.name, out, {}};
  synchronised(options.coordinator, true, [&] {
    std::vector<int> runs;
    for (int run = 1; run <= config.runs; ++run) {
      if (mine(run)) runs.push_back(run);
    }
    // Whole runs go to the threads, so no core waits at a run's per-generation barrier; a
    // run's own evaluations are spread too, which keeps every core busy near the end.
    std::mutex finished;
    auto run_one = [&](int run) {
      if (stop_requested()) return;
      const std::optional<RunSummary> result = runner.run(run, config.runs);
      if (!result) return;
      const std::lock_guard<std::mutex> lock(finished);
      progress.run_done(config.name, run, config.runs, result->final_best, result->best_ever);
      summary.runs.push_back(*result);
      if (ranks == 1) {
        write_summary_csv(out / result_files::kSummaryFile, collect_finished(config, out, summary));
      }
    };
    if (!options.concurrent_runs) {
      for (int run : runs) run_one(run);
    } else {
      threads::parallel_for(
          tbb::blocked_range<size_t>(0, runs.size(), 1),
          [&](const tbb::blocked_range<size_t>& range) {
            for (size_t k = range.begin(); k != range.end(); ++k) run_one(runs[k]);
          },
          tbb::simple_partitioner());
    }
    std::sort(summary.runs.begin(), summary.runs.end(),
              [](const RunSummary& a, const RunSummary& b) { return a.run < b.run; });
  });
  if (rank == 0) {
    summary.runs = collect_finished(config, out, summary);
    write_summary_csv(out / result_files::kSummaryFile, summary.runs);
  }
  return summary;
}

std::vector<ExperimentSummary> run_suite(const SuiteConfig& suite, const PluginRegistry& plugins,
                                         const RunOptions& options) {
  const fs::path out = options.out.empty() ? suite.output : options.out;
  std::vector<ExperimentSummary> summaries;
  std::vector<Problem> refused;  // a damaged experiment does not keep the others from resuming
  for (const ExperimentConfig& experiment : suite.experiments) {
    RunOptions experiment_options = options;
    experiment_options.out = out / experiment.name;
    if (stop_requested()) break;
    try {
      summaries.push_back(run_experiment(experiment, plugins, experiment_options));
    } catch (const InputError& e) {
      if (!options.resume) throw;
      refused.insert(refused.end(), e.problems().begin(), e.problems().end());
    }
  }
  if (!refused.empty()) throw InputError(refused);
  return summaries;
}

std::string final_fitness_table(const std::vector<ExperimentSummary>& experiments) {
  size_t width = 10;
  for (const ExperimentSummary& e : experiments) width = std::max(width, e.name.size());
  std::string text;
  char line[256];
  std::snprintf(line, sizeof(line), "%-*s %5s %10s %10s %10s\n", static_cast<int>(width),
                "condition", "runs", "median", "q25", "q75");
  text += line;
  for (const ExperimentSummary& e : experiments) {
    std::vector<double> finals;
    for (const RunSummary& r : e.runs) finals.push_back(r.final_best);
    std::snprintf(line, sizeof(line), "%-*s %5zu %10.4f %10.4f %10.4f\n", static_cast<int>(width),
                  e.name.c_str(), finals.size(), neat::quantile(finals, 0.5),
                  neat::quantile(finals, 0.25), neat::quantile(finals, 0.75));
    text += line;
  }
  return text;
}

}  // namespace morphodev
