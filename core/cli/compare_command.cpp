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
#include "morphodev/experiment/evaluator.hpp"
#include "morphodev/experiment/results.hpp"
#include "morphodev/neat/genome.hpp"
#include "morphodev/neat/innovation_database.hpp"
#include "morphodev/neat/rng.hpp"
#include "morphodev/plugin_registry.hpp"

namespace morphodev::cli {
namespace {

struct CompareOptions {
  std::string experiment;
  std::string physics = "physics.ode,physics.simbody";
  int genomes = 10;
  std::uint64_t seed = 1;
  std::vector<std::string> champions;
  bool json = false;
};

/// One genome to compare, with the generation whose morphology it is evaluated on.
struct Subject {
  std::string label;
  neat::Genome genome;
  int generation = 0;
  double recorded_fitness = 0.0;
  bool has_recorded = false;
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
  const std::vector<std::string> names = split_names(options.physics);
  if (names.empty()) throw InputError("", "--physics", "a comma-separated list of physics plugins");
  const PluginRegistry& plugins = PluginRegistry::instance();
  const bool from_results = is_experiment_results(options.experiment);
  const ExperimentConfig config = from_results
                                      ? load_results_experiment(options.experiment, plugins)
                                      : load_experiment(options.experiment, plugins);
  const std::string notice = from_results || config.robot_embedded ? robot_notice(config) : "";
  if (!notice.empty()) std::cerr << "morphodev: " << notice << "\n";
  const Evaluator evaluator(config, plugins);
  std::vector<std::shared_ptr<PhysicsBackend>> backends;
  for (const std::string& name : names) {
    const nlohmann::json params =
        name == config.physics.plugin ? config.physics.params : nlohmann::json::object();
    const nlohmann::json resolved =
        plugins.resolve_parameters(PluginKind::kPhysics, name, params, "--physics", "/physics");
    backends.push_back(plugins.create<PhysicsBackend>(name, resolved));
  }
  std::vector<Subject> subjects;
  neat::InnovationDatabase innovations;
  neat::Rng rng(options.seed);
  const int outputs = static_cast<int>(evaluator.robot_at(config.generations).controlled.size());
  for (int g = 0; g < options.genomes; ++g) {
    subjects.push_back(Subject{"random-" + std::to_string(g + 1),
                               neat::Genome::minimal(2, outputs, config.neat, innovations, rng),
                               config.generations, 0.0, false});
  }
  for (const std::string& file : options.champions) {
    Champion champion = read_champion(file);
    subjects.push_back(
        Subject{file, std::move(champion.genome), champion.generation, champion.fitness, true});
  }
  if (subjects.empty()) throw InputError("", "--genomes", "at least one genome or --champion");

  std::vector<std::vector<EvaluationResult>> results(subjects.size());
  std::vector<double> cpu_ms(backends.size(), 0.0);
  for (size_t b = 0; b < backends.size(); ++b) {
    const std::clock_t start = std::clock();
    for (size_t s = 0; s < subjects.size(); ++s) {
      const RobotInstance robot = evaluator.robot_at(subjects[s].generation);
      results[s].push_back(evaluator.evaluate_with(*backends[b], subjects[s].genome, robot));
    }
    cpu_ms[b] = 1000.0 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC /
                static_cast<double>(subjects.size());
  }

  if (options.json) {
    nlohmann::json report{{"experiment", options.experiment}, {"backends", names}};
    for (size_t b = 0; b < names.size(); ++b) report["cpu_ms_per_evaluation"][names[b]] = cpu_ms[b];
    for (size_t s = 0; s < subjects.size(); ++s) {
      nlohmann::json row{{"genome", subjects[s].label}, {"generation", subjects[s].generation}};
      if (subjects[s].has_recorded) row["recorded_fitness"] = subjects[s].recorded_fitness;
      for (size_t b = 0; b < names.size(); ++b) {
        row["fitness"][names[b]] = results[s][b].fitness;
        row["sane"][names[b]] = results[s][b].sane;
      }
      report["genomes"].push_back(row);
    }
    std::cout << report.dump(2) << '\n';
    return 0;
  }
  std::printf("compare: experiment %s, %zu genomes\n", config.name.c_str(), subjects.size());
  std::printf("%-28s %10s", "genome", "recorded");
  for (const std::string& name : names) std::printf(" %16s", name.c_str());
  std::printf("\n");
  for (size_t s = 0; s < subjects.size(); ++s) {
    std::string label = subjects[s].label;
    if (label.size() > 28) label = "..." + label.substr(label.size() - 25);
    if (subjects[s].has_recorded) {
      std::printf("%-28s %10.4f", label.c_str(), subjects[s].recorded_fitness);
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
  command->add_option("--physics", options->physics, "Comma-separated physics plugins")
      ->capture_default_str();
  command->add_option("--genomes", options->genomes, "Random minimal genomes to compare")
      ->capture_default_str();
  command->add_option("--seed", options->seed, "Seed of the random genomes")->capture_default_str();
  command->add_option("--champion", options->champions,
                      "champion.json files (transfer check), evaluated at their generation");
  command->add_flag("--json", options->json, "Print one JSON object");
  command->callback([options, &action] { action = [options] { return compare(*options); }; });
}

}  // namespace morphodev::cli
