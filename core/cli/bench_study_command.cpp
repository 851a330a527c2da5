/// @file
/// `morphodev bench study [--experiment FILE] [--generations N] [--runs R] [--threads T]`:
/// runs R runs x N generations of a real paper condition with everything on (fitness reuse,
/// whole runs scheduled on the threads), and from the measured rate predicts the wall time of
/// the whole study (every experiment of the suite, runs x generations x population). By default
/// the runs are whole (the experiment's generations), one per thread: the reused share grows
/// over a run, so only whole runs measure it.

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "morphodev/errors.hpp"
#include "morphodev/experiment/config.hpp"
#include "morphodev/experiment/result_files.hpp"
#include "morphodev/experiment/runner.hpp"
#include "morphodev/experiment/worker_threads.hpp"
#include "morphodev/plugin_registry.hpp"

namespace morphodev::cli {
namespace {

namespace fs = std::filesystem;

struct BenchStudyOptions {
  std::string experiment = MORPHODEV_SOURCE_DIR "/experiments/paper_2020/nodev.json";
  std::string suite = MORPHODEV_SOURCE_DIR "/experiments/paper_2020/suite.json";
  std::string params;   // JSON object overriding physics parameters
  int generations = 0;  // 0: the experiment's own
  int runs = 0;         // 0: one per thread
  int threads = 0;      // 0: all cores
  bool reuse = true;
  int reuse_generations = RunOptions{}.reuse_generations;
  bool concurrent_runs = true;
  bool json = false;
};

/// Genomes and reused evaluations over every generations.csv under a results folder.
void count_evaluations(const fs::path& out, long long& genomes, long long& reused) {
  genomes = 0;
  reused = 0;
  for (const auto& entry : fs::directory_iterator(out)) {
    const fs::path file = entry.path() / result_files::kGenerationsFile;
    if (!fs::exists(file)) continue;
    const result_files::CsvTable table = result_files::read_csv(file);
    const std::size_t evaluations = table.column("evaluations");  // cumulative
    const std::size_t reused_column = table.column("reused_evaluations");
    long long previous = 0;
    for (const std::vector<std::string>& cells : table.rows) {
      const long long cumulative = std::stoll(cells[evaluations]);
      genomes += cumulative - previous;
      previous = cumulative;
      reused += std::stoll(cells[reused_column]);
    }
  }
}

std::string hours(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f h", seconds / 3600.0);
  return text;
}

int bench_study(const BenchStudyOptions& options) {
  if (options.generations < 0) {
    throw InputError("", "--generations", "0 (the experiment's own) or more");
  }
  if (options.runs < 0) throw InputError("", "--runs", "0 (one per thread) or more");
  if (options.threads < 0) throw InputError("", "--threads", "0 (all cores) or more");
  const PluginRegistry& plugins = PluginRegistry::instance();
  const int threads = worker_threads(options.threads);
  ExperimentConfig config = load_experiment(options.experiment, plugins);
  if (!options.params.empty()) {
    const nlohmann::json overrides = nlohmann::json::parse(options.params, nullptr, false);
    if (!overrides.is_object()) throw InputError("", "--params", "a JSON object");
    nlohmann::json merged = config.physics.params;
    merged.update(overrides);
    config.physics.params = plugins.resolve_parameters(PluginKind::kPhysics, config.physics.plugin,
                                                       merged, "--params", "/physics");
  }
  const int whole_run = config.generations;
  if (options.generations > 0) config.generations = options.generations;
  const bool whole_runs = config.generations == whole_run;
  const SuiteConfig suite = load_suite(options.suite, plugins);
  long long study_evaluations = 0;
  for (const ExperimentConfig& e : suite.experiments) {
    study_evaluations += static_cast<long long>(e.runs) * e.generations * e.neat.population_size;
  }

  RunOptions run_options;
  run_options.out =
      fs::temp_directory_path() / ("morphodev-bench-study-" + std::to_string(getpid()));
  run_options.force = true;
  run_options.threads = threads;
  run_options.runs = options.runs > 0 ? options.runs : threads;
  run_options.progress = false;
  run_options.reuse_fitness = options.reuse;
  run_options.reuse_generations = options.reuse_generations;
  run_options.concurrent_runs = options.concurrent_runs;
  const std::clock_t cpu0 = std::clock();
  const auto start = std::chrono::steady_clock::now();
  run_experiment(config, plugins, run_options);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpu = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  long long genomes = 0, reused = 0;
  count_evaluations(run_options.out, genomes, reused);
  fs::remove_all(run_options.out);
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) < 1) load[0] = -1;

  const double per_second = genomes / wall;
  const double cpu_ms_per_genome = 1000.0 * cpu / genomes;
  const long long simulated = genomes - reused;
  const double predicted_wall = study_evaluations / per_second;
  const double predicted_idle = study_evaluations * cpu_ms_per_genome / 1000.0 / threads;
  nlohmann::json report{{"experiment", config.name},
                        {"physics", config.physics.plugin},
                        {"physics_params", config.physics.params},
                        {"runs", *run_options.runs},
                        {"generations", config.generations},
                        {"whole_runs", whole_runs},
                        {"threads", threads},
                        {"reuse", options.reuse},
                        {"reuse_generations", options.reuse_generations},
                        {"concurrent_runs", options.concurrent_runs},
                        {"load_average", load[0]},
                        {"genomes", genomes},
                        {"simulated", simulated},
                        {"reused", reused},
                        {"reused_share", static_cast<double>(reused) / genomes},
                        {"wall_s", wall},
                        {"cpu_s", cpu},
                        {"genomes_per_second", per_second},
                        {"cpu_ms_per_genome", cpu_ms_per_genome},
                        {"cpu_ms_per_simulation", simulated > 0 ? 1000.0 * cpu / simulated : 0.0},
                        {"cpu_use", cpu / wall / threads},
                        {"study_evaluations", study_evaluations},
                        {"predicted_study_wall_s", predicted_wall},
                        {"predicted_study_wall_s_idle", predicted_idle}};
  if (options.json) {
    std::cout << report.dump(2) << '\n';
    return 0;
  }
  std::printf(
      "bench study: %s (%s), %d runs x %d generations x %d genomes, %d threads, reuse %s, "
      "%s, load average %.1f\n",
      config.name.c_str(), config.physics.plugin.c_str(), *run_options.runs, config.generations,
      config.neat.population_size, threads, options.reuse ? "on" : "off",
      options.concurrent_runs ? "runs in parallel" : "one run at a time", load[0]);
  std::printf("genomes %lld, simulated %lld, reused %lld (%.1f %%)\n", genomes, simulated, reused,
              100.0 * reused / genomes);
  std::printf("wall %.2f s, cpu %.2f s (%.0f %% of %d threads), %.1f genomes/s\n", wall, cpu,
              100.0 * cpu / wall / threads, threads, per_second);
  std::printf("cpu ms per genome %.2f, per simulation %.2f\n", cpu_ms_per_genome,
              simulated > 0 ? 1000.0 * cpu / simulated : 0.0);
  std::printf(
      "study (%s): %lld evaluations; predicted wall time at this rate %s; on %d idle "
      "cores (cpu time / %d) %s\n",
      suite.name.c_str(), study_evaluations, hours(predicted_wall).c_str(), threads, threads,
      hours(predicted_idle).c_str());
  if (whole_runs) {
    std::printf("the reuse share of whole runs of one condition stands for the whole study\n");
  } else {
    std::printf(
        "the reuse share of the first %d of %d generations of one condition stands for "
        "the whole study; the share grows over a run, so whole runs (the default "
        "--generations 0) predict better\n",
        config.generations, whole_run);
  }
  return 0;
}

}  // namespace

void add_bench_study_command(CLI::App& bench, Action& action) {
  auto options = std::make_shared<BenchStudyOptions>();
  CLI::App* command = bench.add_subcommand(
      "study", "Genomes per second of a paper condition with everything on; predicts the study");
  command->add_option("--experiment", options->experiment, "The condition to run")
      ->capture_default_str();
  command->add_option("--suite", options->suite, "The study whose time is predicted")
      ->capture_default_str();
  command->add_option("--params", options->params, "JSON object overriding the physics parameters");
  command
      ->add_option("--generations", options->generations,
                   "Generations per run (0: the experiment's own)")
      ->capture_default_str();
  command->add_option("--runs", options->runs, "Runs (0: one per thread)")->capture_default_str();
  command->add_option("--threads", options->threads, kThreadsHelp)->capture_default_str();
  command->add_flag("!--no-reuse", options->reuse, "Simulate every genome");
  command
      ->add_option("--reuse-generations", options->reuse_generations,
                   "Generations a result is kept for reuse after its last use")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  command->add_flag("!--one-run-at-a-time", options->concurrent_runs,
                    "Run the runs one after another, each generation spread on the threads");
  command->add_flag("--json", options->json, "Print one JSON object");
  command->callback([options, &action] { action = [options] { return bench_study(*options); }; });
}

}  // namespace morphodev::cli
