#include <charconv>
#include <cstdio>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "morphodev/experiment/replay.hpp"
#include "morphodev/experiment/trajectory.hpp"
#include "morphodev/io/number_text.hpp"

namespace morphodev::cli {

namespace fs = std::filesystem;

namespace {

struct EvaluateArguments {
  std::string source;
  std::string experiment;
  int generation = -1;
  std::string trajectory;
  std::vector<std::string> physics;
  std::vector<std::string> settings;
};

/// The --set NAME=VALUE morphology overrides, checked against the robot's parameters.
MorphologyParameters parse_settings(const std::vector<std::string>& settings,
                                    const RobotModel& robot) {
  MorphologyParameters values;
  for (const std::string& setting : settings) {
    const std::size_t eq = setting.find('=');
    const std::string name = setting.substr(0, eq);
    const MorphologyParameterSpec* spec = nullptr;
    for (const MorphologyParameterSpec& p : robot.morphology_parameters()) {
      if (p.name == name) spec = &p;
    }
    if (spec == nullptr) {
      std::string known;
      for (const MorphologyParameterSpec& p : robot.morphology_parameters()) {
        known += (known.empty() ? "" : ", ") + p.name;
      }
      throw InputError("", "--set",
                       "expected NAME=VALUE with NAME a morphology parameter of " + robot.name() +
                           " (" + known + "), got \"" + setting + "\"");
    }
    double value = 0.0;
    const char* begin = setting.c_str() + (eq == std::string::npos ? setting.size() : eq + 1);
    const char* end = setting.c_str() + setting.size();
    const auto parsed = std::from_chars(begin, end, value);
    if (eq == std::string::npos || begin == end || parsed.ec != std::errc() || parsed.ptr != end ||
        value < spec->min || value > spec->max) {
      throw InputError("", "--set",
                       "expected " + name + "=VALUE with VALUE a number in [" +
                           format_double(spec->min) + ", " + format_double(spec->max) +
                           "], got \"" + setting + "\"");
    }
    values[name] = value;
  }
  return values;
}

int evaluate(const EvaluateArguments& arguments) {
  const PluginRegistry& plugins = PluginRegistry::instance();
  const ChampionSources sources = find_champions(arguments.source, !arguments.experiment.empty());
  const ExperimentConfig config = arguments.experiment.empty()
                                      ? load_results_experiment(sources.experiment_folder, plugins)
                                      : load_experiment(arguments.experiment, plugins);
  const std::string notice =
      arguments.experiment.empty() || config.robot_embedded ? robot_notice(config) : "";
  if (!notice.empty()) std::cerr << "morphodev: " << notice << "\n";
  const Evaluator evaluator(config, plugins);
  const MorphologyParameters overrides = parse_settings(arguments.settings, *config.robot);

  std::vector<std::string> backends = arguments.physics;
  if (backends.empty()) backends.push_back(config.physics.plugin);
  const std::vector<std::shared_ptr<PhysicsBackend>> physics =
      replay_backends(config, backends, plugins);
  if (!arguments.trajectory.empty() && sources.champion_files.size() != 1) {
    throw InputError("", "--trajectory", "a trajectory needs exactly one champion to evaluate");
  }

  if (!overrides.empty()) {
    std::printf("morphology:");
    for (const auto& [name, value] : overrides) {
      std::printf(" %s=%s", name.c_str(), format_double(value).c_str());
    }
    std::printf(" (set), the rest as the development strategy gives them\n");
  }
  std::printf("%-40s %6s %12s", "champion", "gen", "recorded");
  for (const std::string& name : backends) std::printf(" %16s %9s", name.c_str(), "ms");
  std::printf("\n");
  bool all_match = true;
  for (const fs::path& file : sources.champion_files) {
    const Champion champion = read_champion(file);
    std::unique_ptr<TrajectoryWriter> writer;
    if (!arguments.trajectory.empty()) {
      writer = std::make_unique<TrajectoryWriter>(arguments.trajectory);
    }
    const ChampionReplay done = replay_champion(evaluator, backends, physics, champion,
                                                arguments.generation, overrides, writer.get());
    std::printf("%-40s %6d %12.6f", file.string().c_str(), done.generation, champion.fitness);
    for (const Replay& replayed : done.replays) {
      std::printf(" %16.6f %9.2f", replayed.result.fitness, replayed.wall_ms);
      if (!replayed.result.sane) std::printf(" (blew up)");
    }
    std::printf("\n");
    all_match = all_match && done.reproduced;
  }
  if (!all_match) {
    std::cerr << "morphodev: a re-evaluated fitness differs from the recorded one\n";
    return 1;
  }
  if (!arguments.trajectory.empty()) std::cout << "trajectory: " << arguments.trajectory << "\n";
  return 0;
}

}  // namespace

void add_evaluate_command(CLI::App& app, Action& action) {
  auto arguments = std::make_shared<EvaluateArguments>();
  CLI::App* command = app.add_subcommand(
      "evaluate",
      "Re-run saved champions: check their fitness, compare backends, write a trajectory");
  command
      ->add_option("source", arguments->source,
                   "An experiment's results folder, a run folder, or a champion/genome file")
      ->required();
  command->add_option("--experiment", arguments->experiment,
                      "Experiment file to evaluate under (default: the results' experiment.json)");
  command->add_option("--generation", arguments->generation,
                      "Use this generation's morphology (default: the champion's)");
  command->add_option("--trajectory", arguments->trajectory,
                      "Write time and pose of every body to this CSV");
  command
      ->add_option("--physics", arguments->physics,
                   "Physics backends to evaluate on, comma-separated (default: the experiment's)")
      ->delimiter(',');
  command->add_option("--set", arguments->settings,
                      "Morphology parameter NAME=VALUE overriding the development strategy's "
                      "(repeatable), e.g. --set motion_range_scale=0.983");
  command->callback(
      [arguments, &action] { action = [arguments] { return evaluate(*arguments); }; });
}

}  // namespace morphodev::cli
