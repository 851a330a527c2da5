/// @file
/// `morphodev compare EXPERIMENT|RESULTS --physics A,B [--genomes N] [--seed S]
/// [--champion FILE]... [--json]`: the same genomes evaluated under the experiment (a results
/// folder: its recorded experiment and robot) on each physics backend, fitness
/// side by side and CPU time per evaluation. Champions (run-NN/champion.json) are evaluated at
/// the morphology of their generation: a transfer check of controllers evolved on one backend.

#include <cstdio>
#include <ctime>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "morphodev/errors.hpp"
#include "morphodev/experiment/config.hpp"
#include "morphodev/experiment/replay.hpp"
#include "morphodev/plugin_registry.hpp"

namespace morphodev::cli {
namespace {

struct CompareOptions {
  std::string experiment;
  /// Empty: every physics plugin found.
  std::string physics;
  int genomes = 10;
  std::uint64_t seed = 1;
  std::vector<std::string> champions;
  bool json = false;
};

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> names;
  std::stringstream stream(text);
  std::string name;
  while (std::getline(stream, name, ',')) {
    if (!name.empty()) names.push_back(name);
  }
  return names;
}

int compare(const CompareOptions& options) {
  if (options.genomes < 0) throw InputError("", "--genomes", "0 or more");
  const PluginRegistry& plugins = PluginRegistry::instance();
  const std::vector<std::string> names = options.physics.empty()
                                             ? plugins.names(PluginKind::kPhysics)
                                             : split_names(options.physics);
  if (names.empty()) throw InputError("", "--physics", "a comma-separated list of physics plugins");
  const bool from_results = is_experiment_results(options.experiment);
  const ExperimentConfig config = from_results
                                      ? load_results_experiment(options.experiment, plugins)
                                      : load_experiment(options.experiment, plugins);
  const std::string notice = from_results || config.robot_embedded ? robot_notice(config) : "";
  if (!notice.empty()) std::cerr << "morphodev: " << notice << "\n";
  const Evaluator evaluator(config, plugins);
  const std::vector<std::shared_ptr<PhysicsBackend>> backends =
      replay_backends(config, names, plugins);
  std::vector<ReplaySubject> subjects = random_subjects(evaluator, options.genomes, options.seed);
  for (const std::string& file : options.champions) {
    subjects.push_back(champion_subject(read_champion(file)));
  }
  if (subjects.empty()) throw InputError("", "--genomes", "at least one genome or --champion");
  const BackendComparison comparison =
      compare_backends(evaluator, names, backends, std::move(subjects));
  const std::vector<ReplaySubject>& compared = comparison.subjects;
  const std::vector<std::vector<EvaluationResult>>& results = comparison.results;
  const std::vector<double>& cpu_ms = comparison.cpu_ms_per_evaluation;

  if (options.json) {
    nlohmann::json report{{"experiment", options.experiment}, {"backends", names}};
    for (size_t b = 0; b < names.size(); ++b) report["cpu_ms_per_evaluation"][names[b]] = cpu_ms[b];
    for (size_t s = 0; s < compared.size(); ++s) {
      nlohmann::json row{{"genome", compared[s].label}, {"generation", compared[s].generation}};
      if (compared[s].recorded_fitness) row["recorded_fitness"] = *compared[s].recorded_fitness;
      for (size_t b = 0; b < names.size(); ++b) {
        row["fitness"][names[b]] = results[s][b].fitness;
        row["sane"][names[b]] = results[s][b].sane;
      }
      report["genomes"].push_back(row);
    }
    std::cout << report.dump(2) << '\n';
    return 0;
  }
  std::printf("compare: experiment %s, %zu genomes\n", config.name.c_str(), compared.size());
  std::printf("%-28s %10s", "genome", "recorded");
  for (const std::string& name : names) std::printf(" %16s", name.c_str());
  std::printf("\n");
  for (size_t s = 0; s < compared.size(); ++s) {
    std::string label = compared[s].label;
    if (label.size() > 28) label = "..." + label.substr(label.size() - 25);
    if (compared[s].recorded_fitness) {
      std::printf("%-28s %10.4f", label.c_str(), *compared[s].recorded_fitness);
    } else {
      std::printf("%-28s %10s", label.c_str(), "-");
    }
    for (size_t b = 0; b < names.size(); ++b) {
      std::printf(" %15.4f%s", results[s][b].fitness, results[s][b].sane ? " " : "!");
    }
    std::printf("\n");
  }
  std::printf("%-28s %10s", "cpu ms / evaluation", "");
  for (double ms : cpu_ms) std::printf(" %16.2f", ms);
  std::printf("\n(! = the simulation blew up; its fitness is the experiment's floor)\n");
  return 0;
}

}  // namespace

void add_compare_command(CLI::App& app, Action& action) {
  auto options = std::make_shared<CompareOptions>();
  CLI::App* command = app.add_subcommand(
      "compare", "The same genomes on several physics backends: fitness side by side, CPU time");
  command
      ->add_option(
          "experiment", options->experiment,
          "Experiment file, or an experiment's results folder (its recorded robot is used)")
      ->required();
  command->add_option("--physics", options->physics,
                      "Comma-separated physics plugins (default: every physics plugin found)");
  command->add_option("--genomes", options->genomes, "Random minimal genomes to compare")
      ->capture_default_str();
  command->add_option("--seed", options->seed, "Seed of the random genomes")->capture_default_str();
  command->add_option("--champion", options->champions,
                      "champion.json files (transfer check), evaluated at their generation");
  command->add_flag("--json", options->json, "Print one JSON object");
  command->callback([options, &action] { action = [options] { return compare(*options); }; });
}

}  // namespace morphodev::cli
