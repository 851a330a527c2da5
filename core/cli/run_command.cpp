#include <csignal>
#include <iostream>

#include "commands.hpp"
#include "morphodev/experiment/config.hpp"
#include "morphodev/experiment/crash_report.hpp"
#include "morphodev/experiment/runner.hpp"
#include "morphodev/experiment/stop_request.hpp"
#include "morphodev/experiment/worker_threads.hpp"
#include "morphodev/io/json_file.hpp"
#include "morphodev/plugin_registry.hpp"
#include "mpi_coordinator.hpp"

namespace morphodev::cli {

namespace {

struct RunArguments {
  std::string file;
  RunOptions options;
  int runs = 0;
  int only_run = 0;
  int stop_after = 0;
  bool quiet = false;
  bool analyze = false;
  bool no_reuse = false;
};

/// The command that resumes this run.
std::string resume_command(const RunArguments& arguments) {
  std::string command = "morphodev run " + arguments.file;
  if (!arguments.options.out.empty()) command += " --out " + arguments.options.out.string();
  if (arguments.runs > 0) command += " --runs " + std::to_string(arguments.runs);
  if (arguments.only_run > 0) command += " --only-run " + std::to_string(arguments.only_run);
  return command + " --resume";
}

int run(const RunArguments& arguments) {
  install_stop_handlers();
  install_crash_report(
      "\nmorphodev: crashed (most likely in a plugin); every finished generation is saved. "
      "Resume with: " + resume_command(arguments) + "\n");
  const PluginRegistry& plugins = PluginRegistry::instance();
  RunOptions options = arguments.options;
  if (arguments.runs > 0) options.runs = arguments.runs;
  if (arguments.only_run > 0) options.only_run = arguments.only_run;
  if (arguments.stop_after > 0) options.stop_after_generations = arguments.stop_after;
  if (options.recover) options.resume = true;
  options.progress = !arguments.quiet;
  options.reuse_fitness = !arguments.no_reuse;
  options.coordinator = process_coordinator();
  const nlohmann::json document = read_json_file(arguments.file);
  std::vector<ExperimentSummary> summaries;
  std::filesystem::path out;
  if (detect_file_kind(document) == FileKind::kSuite) {
    const SuiteConfig suite = load_suite(arguments.file, plugins);
    out = options.out.empty() ? suite.output : options.out;
    summaries = run_suite(suite, plugins, options);
  } else {
    const ExperimentConfig experiment = load_experiment(arguments.file, plugins);
    out = options.out.empty() ? experiment.output : options.out;
    summaries.push_back(run_experiment(experiment, plugins, options));
  }
  const bool root = options.coordinator == nullptr || options.coordinator->rank() == 0;
  if (stop_requested()) {
    const int signal = stop_signal();
    if (root) {
      std::cerr << "\nmorphodev: stopped by " << (signal == SIGINT ? "SIGINT" : "SIGTERM")
                << " after the last whole generation; every finished generation is saved in "
                << out.string() << ".\nResume with: " << resume_command(arguments) << "\n";
    }
    return 128 + signal;
  }
  if (!root) return 0;
  std::cout << "\nFinal-generation best fitness per condition:\n"
            << final_fitness_table(summaries) << "\nResults in " << out.string() << "\n";
  if (arguments.analyze) return run_analysis(out, {});
  std::cout << "Statistics and figures: morphodev analyze " << out.string() << "\n";
  return 0;
}

}  // namespace

void add_run_command(CLI::App& app, Action& action) {
  auto arguments = std::make_shared<RunArguments>();
  CLI::App* command = app.add_subcommand("run", "Run an experiment or a suite");
  command->add_option("file", arguments->file, "Experiment or suite JSON file")->required();
  command->add_option("--out", arguments->options.out, "Output folder (default: the file's)");
  command->add_option("--threads", arguments->options.threads, kThreadsHelp)
      ->check(CLI::NonNegativeNumber);
  command->add_option("--runs", arguments->runs, "Override the number of runs")
      ->check(CLI::PositiveNumber);
  command->add_option("--only-run", arguments->only_run, "Run only run K (1-based)")
      ->check(CLI::PositiveNumber);
  command->add_option("--stop-after", arguments->stop_after,
                      "Stop each run cleanly after N new generations (resume later)")
      ->check(CLI::PositiveNumber);
  command->add_option("--evaluation-limit", arguments->options.evaluation_limit,
                      "Seconds one evaluation may take before the run ends as hung, exit code 3 "
                      "(0: no limit)")
      ->check(CLI::NonNegativeNumber)
      ->default_val(600);
  command->add_flag("--resume", arguments->options.resume, "Continue from the checkpoints");
  command->add_flag("--recover", arguments->options.recover,
                    "With --resume: repair damaged run folders from checkpoint.prev.json and the "
                    "checkpoint (see docs/reliability.md)");
  command->add_flag("--force", arguments->options.force, "Overwrite an existing output folder");
  command->add_flag("--quiet", arguments->quiet, "No progress output");
  command->add_flag("--no-reuse", arguments->no_reuse,
                    "Simulate every genome, even one whose joint targets the run simulated on "
                    "the same body before (results are identical)");
  command->add_option("--reuse-generations", arguments->options.reuse_generations,
                      "Generations a simulated result is kept for reuse after its last use "
                      "(results are identical for any value)")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  command->add_flag("--analyze", arguments->analyze,
                    "Afterwards, write the statistics and figures (morphodev analyze)");
  command->callback([arguments, &action] { action = [arguments] { return run(*arguments); }; });
}

}  // namespace morphodev::cli
