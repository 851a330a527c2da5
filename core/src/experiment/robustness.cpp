#include "morphodev/experiment/robustness.hpp"

#include <memory>
#include <sstream>

#include <tbb/blocked_range.h>

#include "morphodev/errors.hpp"
#include "morphodev/experiment/evaluator.hpp"
#include "morphodev/experiment/result_files.hpp"
#include "morphodev/experiment/results.hpp"
#include "morphodev/io/number_text.hpp"
#include "morphodev/parallel_for.hpp"

namespace morphodev {

namespace fs = std::filesystem;

std::vector<Perturbation> robustness_perturbations(const MorphologyParameters& final_morphology,
                                                   const RobustnessOptions& options) {
  std::vector<Perturbation> perturbations{{"none", 0.0, final_morphology}};
  for (double amount : options.amounts) {
    MorphologyParameters leg = final_morphology;
    const double extension = leg[options.leg_parameter];
    leg[options.leg_parameter] = extension + amount * (options.leg_base_length + extension);
    perturbations.push_back({"leg_length", amount, std::move(leg)});
    MorphologyParameters range = final_morphology;
    range[options.range_parameter] *= 1.0 + amount;
    perturbations.push_back({"motion_range", amount, std::move(range)});
  }
  return perturbations;
}

std::vector<fs::path> robustness_experiments(const fs::path& folder,
                                             const std::vector<std::string>& conditions,
                                             std::vector<std::string>* missing) {
  std::vector<fs::path> experiments;
  if (is_experiment_results(folder)) {
    experiments.push_back(folder);
  } else {
    for (const fs::path& candidate : experiment_results_in(folder)) {
      const std::string name = candidate.filename().string();
      for (const std::string& wanted : conditions) {
        if (name == wanted) experiments.push_back(candidate);
      }
    }
    for (const std::string& wanted : conditions) {
      if (missing != nullptr && !fs::exists(folder / wanted)) missing->push_back(wanted);
    }
  }
  if (experiments.empty()) {
    throw InputError(folder.string(), "", "no results of the chosen conditions found here");
  }
  return experiments;
}

namespace {

/// One re-evaluation: a champion on a perturbed final morphology.
struct Task {
  std::string condition;
  int run = 0;
  const Evaluator* evaluator = nullptr;
  const neat::Genome* genome = nullptr;
  Perturbation perturbation;
  double fitness = 0.0;
};

}  // namespace

RobustnessStudy run_robustness(const std::vector<fs::path>& experiments,
                               const RobustnessOptions& options, const PluginRegistry& plugins,
                               const std::function<void(const std::string&)>& notify) {
  std::vector<std::unique_ptr<Evaluator>> evaluators;
  std::vector<std::unique_ptr<Champion>> champions;
  std::vector<Task> tasks;
  for (const fs::path& experiment : experiments) {
    const ExperimentConfig config = load_results_experiment(experiment, plugins);
    const std::string notice = robot_notice(config);
    if (!notice.empty() && notify) notify(notice);
    evaluators.push_back(std::make_unique<Evaluator>(config, plugins));
    const Evaluator& evaluator = *evaluators.back();
    MorphologyParameters final_morphology = config.robot->defaults();
    for (const auto& [name, value] : evaluator.morphology_at(config.generations)) {
      final_morphology[name] = value;
    }
    const std::vector<Perturbation> perturbations =
        robustness_perturbations(final_morphology, options);
    for (const fs::path& run : run_folders(experiment)) {
      const fs::path file = run / result_files::kChampionFile;
      if (!fs::exists(file)) continue;
      champions.push_back(std::make_unique<Champion>(read_champion(file)));
      const Champion& champion = *champions.back();
      for (const Perturbation& perturbation : perturbations) {
        tasks.push_back(
            Task{config.name, champion.run, &evaluator, &champion.genome, perturbation, 0.0});
      }
    }
  }
  // Resolve every robot first so a bad perturbation is reported before any work.
  std::vector<RobotInstance> robots;
  robots.reserve(tasks.size());
  for (const Task& task : tasks) {
    robots.push_back(task.evaluator->robot_for(task.perturbation.morphology));
  }
  threads::parallel_for(
      tbb::blocked_range<size_t>(0, tasks.size()), [&](const tbb::blocked_range<size_t>& range) {
        for (size_t i = range.begin(); i != range.end(); ++i) {
          tasks[i].fitness = tasks[i].evaluator->evaluate(*tasks[i].genome, robots[i]).fitness;
        }
      });

  RobustnessStudy study;
  study.champions = static_cast<int>(champions.size());
  double reference = 0.0;
  for (const Task& task : tasks) {
    if (task.perturbation.kind == "none") reference = task.fitness;
    const double normalised = reference != 0.0 ? task.fitness / reference : 0.0;
    study.rows.push_back(RobustnessRow{task.condition, task.run, task.perturbation.kind,
                                       task.perturbation.amount, task.fitness, normalised});
  }
  return study;
}

std::string robustness_csv(const std::vector<RobustnessRow>& rows) {
  std::ostringstream csv;
  csv << result_files::csv_header(result_files::robustness_columns()) << '\n';
  for (const RobustnessRow& row : rows) {
    csv << row.condition << ',' << row.run << ',' << row.perturbation << ','
        << format_double(row.amount) << ',' << format_double(row.fitness) << ','
        << format_double(row.normalised) << '\n';
  }
  return csv.str();
}

}  // namespace morphodev
