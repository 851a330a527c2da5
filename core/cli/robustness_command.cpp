#include <iostream>
#include <memory>

#include <tbb/global_control.h>

#include "commands.hpp"
#include "morphodev/errors.hpp"
#include "morphodev/experiment/result_files.hpp"
#include "morphodev/experiment/robustness.hpp"
#include "morphodev/experiment/worker_threads.hpp"
#include "morphodev/io/atomic_file.hpp"

namespace morphodev::cli {

namespace fs = std::filesystem;

namespace {

struct RobustnessArguments {
  std::string folder;
  RobustnessOptions options;
  int threads = 0;
  std::string out;
};

int robustness(const RobustnessArguments& arguments) {
  const fs::path folder = arguments.folder;
  std::vector<std::string> missing;
  auto say_missing = [&] {
    for (const std::string& name : missing) {
      std::cerr << "robustness: condition " << name << " not in " << folder.string()
                << ", skipped\n";
    }
  };
  std::vector<fs::path> experiments;
  try {
    experiments = robustness_experiments(folder, arguments.options.conditions, &missing);
  } catch (const InputError&) {
    say_missing();
    throw;
  }
  say_missing();
  const WorkerThreads workers(arguments.threads);
  const RobustnessStudy study = run_robustness(
      experiments, arguments.options, PluginRegistry::instance(),
      [](const std::string& notice) { std::cerr << "morphodev: " << notice << "\n"; });
  const fs::path out =
      arguments.out.empty() ? folder / result_files::kRobustnessFile : fs::path(arguments.out);
  write_file_atomically(out, robustness_csv(study.rows));
  std::cout << "robustness: " << study.rows.size() << " evaluations of " << study.champions
            << " champions written to " << out.string() << "\n";
  return 0;
}

}  // namespace

void add_robustness_command(CLI::App& app, Action& action) {
  auto arguments = std::make_shared<RobustnessArguments>();
  CLI::App* command = app.add_subcommand(
      "robustness", "Re-test champions on perturbed final morphologies (leg length, motion range)");
  command->add_option("folder", arguments->folder, "A suite's or an experiment's results folder")
      ->required();
  command
      ->add_option("--conditions", arguments->options.conditions, "Experiments of a suite to test")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--amounts", arguments->options.amounts, "Relative perturbations")
      ->delimiter(',')
      ->capture_default_str();
  command
      ->add_option("--leg-parameter", arguments->options.leg_parameter,
                   "Morphology parameter that lengthens the legs")
      ->capture_default_str();
  command
      ->add_option("--leg-base-length", arguments->options.leg_base_length,
                   "Leg length (m) at zero extension; leg length = base + extension")
      ->capture_default_str();
  command
      ->add_option("--range-parameter", arguments->options.range_parameter,
                   "Morphology parameter that scales the motion range")
      ->capture_default_str();
  command->add_option("--threads", arguments->threads, kThreadsHelp);
  command->add_option("--out", arguments->out, "Output CSV (default: FOLDER/robustness.csv)");
  command->callback(
      [arguments, &action] { action = [arguments] { return robustness(*arguments); }; });
}

}  // namespace morphodev::cli
