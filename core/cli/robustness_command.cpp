#include <cstdio>
#include <iostream>
#include <sstream>

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include "commands.hpp"
#include "morphodev/experiment/evaluator.hpp"
#include "morphodev/experiment/results.hpp"
#include "morphodev/io/atomic_file.hpp"
#include "morphodev/io/number_text.hpp"

namespace morphodev::cli {

namespace fs = std::filesystem;

namespace {

struct RobustnessArguments {
  std::string folder;
  std::vector<std::string> conditions{"nodev", "growth_60", "mr_60"};
  std::vector<double> amounts{-0.10, -0.05, 0.05, 0.10};
  std::string leg_parameter = "leg_extension";
  double leg_base_length = 0.10;
  std::string range_parameter = "motion_range_scale";
  int threads = 0;
  std::string out;
};

/// One re-evaluation: a champion on a perturbed final morphology.
struct Task {
  std::string condition;
  int run = 0;
  std::string perturbation;
  double amount = 0.0;
  const Evaluator* evaluator = nullptr;
  const neat::Genome* genome = nullptr;
  MorphologyParameters morphology;
  double fitness = 0.0;
};

int robustness(const RobustnessArguments& arguments) {
  const PluginRegistry& plugins = PluginRegistry::instance();
  const fs::path folder = arguments.folder;
  std::vector<fs::path> experiments;
  if (is_experiment_results(folder)) {
    experiments.push_back(folder);
  } else {
    for (const fs::path& candidate : experiment_results_in(folder)) {
      const std::string name = candidate.filename().string();
      for (const std::string& wanted : arguments.conditions) {
        if (name == wanted) experiments.push_back(candidate);
      }
    }
    for (const std::string& wanted : arguments.conditions) {
      if (!fs::exists(folder / wanted)) {
        std::cerr << "robustness: condition " << wanted << " not in " << folder.string()
                  << ", skipped\n";
      }
    }
  }
  if (experiments.empty()) {
    throw InputError(folder.string(), "", "no results of the chosen conditions found here");
  }

  std::vector<std::unique_ptr<Evaluator>> evaluators;
  std::vector<std::unique_ptr<Champion>> champions;
  std::vector<Task> tasks;
  for (const fs::path& experiment : experiments) {
    const ExperimentConfig config = load_results_experiment(experiment, plugins);
    const std::string notice = robot_notice(config);
    if (!notice.empty()) std::cerr << "morphodev: " << notice << "\n";
    evaluators.push_back(std::make_unique<Evaluator>(config, plugins));
    const Evaluator& evaluator = *evaluators.back();
    MorphologyParameters final_morphology = config.robot->defaults();
    for (const auto& [name, value] : evaluator.morphology_at(config.generations)) {
      final_morphology[name] = value;
    }
    for (const fs::path& run : run_folders(experiment)) {
      if (!fs::exists(run / "champion.json")) continue;
      champions.push_back(std::make_unique<Champion>(read_champion(run / "champion.json")));
      const Champion& champion = *champions.back();
      auto add = [&](const std::string& perturbation, double amount, MorphologyParameters m) {
        tasks.push_back(Task{config.name, champion.run, perturbation, amount, &evaluator,
                             &champion.genome, std::move(m), 0.0});
      };
      add("none", 0.0, final_morphology);
      for (double amount : arguments.amounts) {
        MorphologyParameters leg = final_morphology;
        const double extension = leg[arguments.leg_parameter];
        leg[arguments.leg_parameter] =
            extension + amount * (arguments.leg_base_length + extension);
        add("leg_length", amount, leg);
        MorphologyParameters range = final_morphology;
        range[arguments.range_parameter] *= 1.0 + amount;
        add("motion_range", amount, range);
      }
    }
  }

  const int threads = arguments.threads > 0 ? arguments.threads : 0;
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0) {
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                  static_cast<size_t>(threads));
  }
  // Resolve every robot first so a bad perturbation is reported before any work.
  std::vector<RobotInstance> robots;
  robots.reserve(tasks.size());
  for (const Task& task : tasks) robots.push_back(task.evaluator->robot_for(task.morphology));
  tbb::parallel_for(size_t{0}, tasks.size(), [&](size_t i) {
    tasks[i].fitness = tasks[i].evaluator->evaluate(*tasks[i].genome, robots[i]).fitness;
  });

  std::ostringstream csv;
  csv << "condition,run,perturbation,amount,fitness,normalised\n";
  double reference = 0.0;
  for (const Task& task : tasks) {
    if (task.perturbation == "none") reference = task.fitness;
    const double normalised = reference != 0.0 ? task.fitness / reference : 0.0;
    csv << task.condition << ',' << task.run << ',' << task.perturbation << ','
        << format_double(task.amount) << ',' << format_double(task.fitness) << ','
        << format_double(normalised) << '\n';
  }
  const fs::path out = arguments.out.empty() ? folder / "robustness.csv" : fs::path(arguments.out);
  write_file_atomically(out, csv.str());
  std::cout << "robustness: " << tasks.size() << " evaluations of " << champions.size()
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
  command->add_option("--conditions", arguments->conditions, "Experiments of a suite to test")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--amounts", arguments->amounts, "Relative perturbations")
      ->delimiter(',')
      ->capture_default_str();
  command->add_option("--leg-parameter", arguments->leg_parameter,
                      "Morphology parameter that lengthens the legs")
      ->capture_default_str();
  command->add_option("--leg-base-length", arguments->leg_base_length,
                      "Leg length (m) at zero extension; leg length = base + extension")
      ->capture_default_str();
  command->add_option("--range-parameter", arguments->range_parameter,
                      "Morphology parameter that scales the motion range")
      ->capture_default_str();
  command->add_option("--threads", arguments->threads, "Worker threads (default: all)");
  command->add_option("--out", arguments->out, "Output CSV (default: FOLDER/robustness.csv)");
  command->callback(
      [arguments, &action] { action = [arguments] { return robustness(*arguments); }; });
}

}  // namespace morphodev::cli
