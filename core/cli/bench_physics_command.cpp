/// @file
/// `morphodev bench physics [--backend NAME] [--threads N] [--evaluations N] [--json]`:
/// evaluations per second of the study's quadruped evaluation through the engine (the core's
/// Evaluator and a physics plugin) with one thread and with all threads, against the backend's
/// bare reference loop (the optional ReferenceLoop interface of the plugin) driving the same
/// robot with the same targets and step count. Prints the ratio engine/bare and the thread
/// scaling.

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "morphodev/errors.hpp"
#include "morphodev/experiment/config.hpp"
#include "morphodev/experiment/evaluator.hpp"
#include "morphodev/experiment/worker_threads.hpp"
#include "morphodev/neat/genome.hpp"
#include "morphodev/neat/innovation_database.hpp"
#include "morphodev/neat/rng.hpp"
#include "morphodev/plugin_registry.hpp"
#include "morphodev/reference_loop.hpp"

namespace morphodev::cli {
namespace {

struct BenchPhysicsOptions {
  std::string backend;  // empty: the experiment's
  std::string params;   // JSON object overriding plugin parameters
  std::string experiment = MORPHODEV_SOURCE_DIR "/experiments/paper_2020/nodev.json";
  int threads = 0;  // 0: all cores
  int evaluations = 100;
  std::uint64_t seed = 1;
  bool json = false;
  bool bare = true;
};

/// Records the controller's targets and the last observed x of body 0.
class Recorder final : public EvaluationObserver {
 public:
  void on_observation(const RobotInstance&, const Observation& observation) override {
    final_x = observation.bodies.at(0).pose.position[0];
  }
  void on_targets(const std::vector<double>& targets) override { this->targets.push_back(targets); }
  std::vector<std::vector<double>> targets;
  double final_x = 0.0;
};

struct Throughput {
  double one_thread = 0.0;       // evaluations per second
  double all_threads = 0.0;      // evaluations per second
  double cpu_ms = 0.0;           // CPU milliseconds per evaluation, one thread
  double parallel_cpu_ms = 0.0;  // process CPU milliseconds per evaluation, all threads
  double final_x = 0.0;
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Times `evaluate` (one evaluation, returns body 0's final x) `evaluations` times on one
/// thread, then spread over `threads`.
template <typename Evaluate>
Throughput measure(int evaluations, int threads, const Evaluate& evaluate) {
  Throughput t;
  evaluate();  // warm-up
  const std::clock_t cpu0 = std::clock();
  const auto start = std::chrono::steady_clock::now();
  for (int e = 0; e < evaluations; ++e) t.final_x = evaluate();
  t.one_thread = evaluations / seconds_since(start);
  t.cpu_ms = 1000.0 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC / evaluations;
  tbb::task_arena arena(threads);
  const std::clock_t parallel_cpu0 = std::clock();
  const auto parallel_start = std::chrono::steady_clock::now();
  arena.execute([&] { tbb::parallel_for(0, evaluations, [&](int) { evaluate(); }); });
  t.all_threads = evaluations / seconds_since(parallel_start);
  t.parallel_cpu_ms =
      1000.0 * static_cast<double>(std::clock() - parallel_cpu0) / CLOCKS_PER_SEC / evaluations;
  return t;
}

int bench_physics(const BenchPhysicsOptions& options) {
  if (options.evaluations < 1) throw InputError("", "--evaluations", "at least 1");
  if (options.threads < 0) throw InputError("", "--threads", "0 (all cores) or more");
  const WorkerThreads workers(options.threads);
  const int threads = workers.count();
  const PluginRegistry& plugins = PluginRegistry::instance();
  ExperimentConfig config = load_experiment(options.experiment, plugins);
  if (!options.backend.empty() && options.backend != config.physics.plugin) {
    config.physics.params = plugins.resolve_parameters(
        PluginKind::kPhysics, options.backend, nlohmann::json::object(), "--backend", "/physics");
    config.physics.plugin = options.backend;
  }
  if (!options.params.empty()) {
    const nlohmann::json overrides = nlohmann::json::parse(options.params, nullptr, false);
    if (!overrides.is_object()) throw InputError("", "--params", "a JSON object");
    nlohmann::json merged = config.physics.params;
    merged.update(overrides);
    config.physics.params = plugins.resolve_parameters(PluginKind::kPhysics, config.physics.plugin,
                                                       merged, "--params", "/physics");
  }
  const Evaluator evaluator(config, plugins);
  const MorphologyParameters morphology = evaluator.morphology_at(config.generations);
  const RobotInstance robot = evaluator.robot_for(morphology);
  neat::InnovationDatabase innovations;
  neat::Rng rng(options.seed);
  const neat::Genome genome = neat::Genome::minimal(2, static_cast<int>(robot.controlled.size()),
                                                    config.neat, innovations, rng);
  Recorder recorder;
  const EvaluationResult probe = evaluator.evaluate(genome, robot, &recorder);
  const int steps_per_control = static_cast<int>(
      std::lround(config.controller.control_period / config.evaluation.physics_step));

  const Throughput engine = measure(options.evaluations, threads, [&] {
    evaluator.evaluate_with(evaluator.physics(), genome, robot);
    return 0.0;
  });
  const auto* reference = dynamic_cast<const ReferenceLoop*>(&evaluator.physics());
  if (options.bare && reference == nullptr) {
    std::cerr << "morphodev: " << config.physics.plugin
              << " offers no reference loop; bare loop skipped\n";
  }
  if (options.bare && reference != nullptr && !probe.sane) {
    std::cerr << "morphodev: the probe evaluation blew up; bare loop skipped\n";
  }
  const bool have_bare = options.bare && reference != nullptr && probe.sane;
  Throughput bare;
  if (have_bare) {
    ReferenceRun run;
    run.settings.step = config.evaluation.physics_step;
    run.warmup_steps =
        static_cast<int>(std::lround(config.evaluation.warmup / config.evaluation.physics_step));
    run.steps_per_control = steps_per_control;
    run.targets = recorder.targets;
    bare = measure(options.evaluations, threads,
                   [&] { return reference->run_reference(robot, run)[0]; });
  }
  const PluginInfo* info = plugins.find(config.physics.plugin);
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) < 1) load[0] = -1;

  nlohmann::json report{{"backend", config.physics.plugin},
                        {"backend_version", info != nullptr ? info->version : ""},
                        {"backend_params", config.physics.params},
                        {"experiment", config.name},
                        {"robot", robot.name},
                        {"physics_steps_per_evaluation", probe.physics_steps},
                        {"evaluations", options.evaluations},
                        {"threads", threads},
                        {"load_average", load[0]},
                        {"engine",
                         {{"one_thread", engine.one_thread},
                          {"all_threads", engine.all_threads},
                          {"cpu_ms_per_evaluation", engine.cpu_ms},
                          {"parallel_cpu_ms_per_evaluation", engine.parallel_cpu_ms},
                          {"scaling", engine.all_threads / engine.one_thread}}}};
  if (have_bare) {
    report["bare"] = {{"name", reference->reference_name()},
                      {"one_thread", bare.one_thread},
                      {"all_threads", bare.all_threads},
                      {"cpu_ms_per_evaluation", bare.cpu_ms},
                      {"parallel_cpu_ms_per_evaluation", bare.parallel_cpu_ms},
                      {"scaling", bare.all_threads / bare.one_thread}};
    report["ratio_engine_over_bare"] = {{"one_thread", engine.one_thread / bare.one_thread},
                                        {"all_threads", engine.all_threads / bare.all_threads},
                                        {"cpu", bare.cpu_ms / engine.cpu_ms}};
    report["same_trajectory"] = bare.final_x == recorder.final_x;
  }
  if (options.json) {
    std::cout << report.dump(2) << '\n';
    return 0;
  }
  std::printf(
      "bench physics: %s %s, robot %s (experiment %s), %lld physics steps per evaluation,"
      " %d evaluations per measurement, load average %.1f\n",
      config.physics.plugin.c_str(), report["backend_version"].get<std::string>().c_str(),
      robot.name.c_str(), config.name.c_str(), static_cast<long long>(probe.physics_steps),
      options.evaluations, load[0]);
  std::printf("%-14s %14s %14s %9s %12s %13s\n", "", "1 thread ev/s", "threads ev/s", "scaling",
              "cpu ms/eval", "par. cpu ms");
  std::printf("%-14s %14.1f %14.1f %8.2fx %12.2f %13.2f\n", "engine", engine.one_thread,
              engine.all_threads, engine.all_threads / engine.one_thread, engine.cpu_ms,
              engine.parallel_cpu_ms);
  if (have_bare) {
    std::printf("%-14s %14.1f %14.1f %8.2fx %12.2f %13.2f\n", "bare loop", bare.one_thread,
                bare.all_threads, bare.all_threads / bare.one_thread, bare.cpu_ms,
                bare.parallel_cpu_ms);
    std::printf("%-14s %14.3f %14.3f %9s %12.3f\n", "engine/bare",
                engine.one_thread / bare.one_thread, engine.all_threads / bare.all_threads, "",
                bare.cpu_ms / engine.cpu_ms);
    std::printf("%s reproduces the engine's trajectory: %s\n", reference->reference_name().c_str(),
                bare.final_x == recorder.final_x ? "yes (bit-identical final position)" : "no");
  }
  std::printf(
      "threads: %d; par. cpu ms = process CPU time per evaluation while all threads run "
      "(equal to cpu ms/eval when nothing is shared: the scaling then only depends on "
      "free cores)\n",
      threads);
  return 0;
}

}  // namespace

void add_bench_physics_command(CLI::App& bench, Action& action) {
  auto options = std::make_shared<BenchPhysicsOptions>();
  CLI::App* command = bench.add_subcommand(
      "physics", "Evaluations per second of the quadruped per physics backend vs its bare loop");
  command->add_option("--backend", options->backend,
                      "Physics plugin to measure (default: the experiment's)");
  command->add_option("--params", options->params,
                      "JSON object overriding the backend's parameters, e.g. "
                      "'{\"solver_iterations\": 10}'");
  command
      ->add_option("--experiment", options->experiment,
                   "Experiment whose robot, controller and evaluation are timed")
      ->capture_default_str();
  command->add_option("--threads", options->threads, kThreadsHelp)->capture_default_str();
  command->add_option("--evaluations", options->evaluations, "Evaluations per measurement")
      ->capture_default_str();
  command->add_option("--seed", options->seed, "Seed of the fixed random controller genome")
      ->capture_default_str();
  command->add_flag("--json", options->json, "Print one JSON object");
  command->add_flag("!--no-bare", options->bare, "Skip the backend's bare reference loop");
  command->callback([options, &action] { action = [options] { return bench_physics(*options); }; });
}

}  // namespace morphodev::cli
