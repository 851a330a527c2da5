#pragma once

/// @file
/// Experiment and suite files (schemas/experiment.schema.json, schemas/suite.schema.json):
/// loading with every default filled, validation that collects every problem, and file-kind
/// detection for `morphodev validate` and `morphodev run`.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphodev/errors.hpp"
#include "morphodev/neat/parameters.hpp"
#include "morphodev/plugin_registry.hpp"
#include "morphodev/robot_model.hpp"

namespace morphodev {

/// A plugin and its parameters.
struct PluginChoice {
  /// Dotted plugin name, "physics.ode".
  std::string plugin;
  /// Parameters resolved: validated against the plugin's schema, defaults filled.
  nlohmann::json params = nlohmann::json::object();
};

/// How network outputs drive the robot.
struct ControllerConfig {
  /// Amplitude of the sine input.
  double input_amplitude = 2.0;
  /// Phase advance of the sine input per control step (rad): input = amplitude * sin(step * k).
  double input_phase_step = 1.0;
  /// Value of the bias input.
  double bias = 1.0;
  /// Seconds between controller updates; a positive multiple of the physics step.
  double control_period = 0.1;
  /// Network activations per control step.
  int activations_per_step = 2;
  /// Whether the network state is flushed before each control step.
  bool flush_per_step = true;
  /// How outputs in [0, 1] become targets; "joint_range" maps them linearly onto each
  /// controlled joint's current target range.
  std::string output_mapping = "joint_range";
};

/// One evaluation of one individual.
struct EvaluationConfig {
  /// Simulated seconds per evaluation; a multiple of the control period.
  double duration = 3.0;
  /// Fixed physics step in seconds.
  double physics_step = 0.005;
  /// Fitness given to an evaluation whose simulation broke down (not sane, or not finite).
  double fitness_floor = 0.0;
  /// Simulated seconds at zero targets before the first control step (the study: one 50 ms
  /// simulation step); 0 or a multiple of physics_step. Not part of duration.
  double warmup = 0.0;
};

/// A fully resolved experiment.
struct ExperimentConfig {
  /// Experiment name (default: the file's stem).
  std::string name;
  /// Free text from the file (may be empty).
  std::string description;
  /// The file it was loaded from, as given.
  std::filesystem::path source_file;
  /// Master seed; run r uses a seed derived from it.
  std::uint64_t seed = 1;
  /// Independent runs.
  int runs = 20;
  /// Generations per run.
  int generations = 300;
  /// The robot file, absolute (in the file: a path relative to the experiment file).
  std::filesystem::path robot_file;
  /// The loaded robot.
  std::shared_ptr<const RobotModel> robot;
  /// Whether the robot came from the document's embedded "robot_model" (as OUT/experiment.json
  /// records it) rather than from robot_file.
  bool robot_embedded = false;
  /// The physics backend.
  PluginChoice physics{"physics.ode", nlohmann::json::object()};
  /// The development strategy.
  PluginChoice development{"development.none", nlohmann::json::object()};
  /// The fitness function.
  PluginChoice fitness{"fitness.forward_distance", nlohmann::json::object()};
  /// Controller settings.
  ControllerConfig controller;
  /// Evaluation settings.
  EvaluationConfig evaluation;
  /// Every NEAT parameter.
  neat::NeatParameters neat;
  /// Output folder as written, relative to the current directory; default "results/<name>".
  std::filesystem::path output;

  /// The fully resolved experiment (every default filled, absolute robot path, the robot itself
  /// as "robot_model", plugin params); parse_experiment() reads it back to an equal config.
  nlohmann::json to_json() const;
};

/// Reads and resolves an experiment file (following "extends").
/// @throws InputError listing every problem found.
ExperimentConfig load_experiment(const std::filesystem::path& file, const PluginRegistry& plugins);

/// Resolves an experiment document; `file` names it in messages and anchors relative paths.
/// @throws InputError listing every problem found.
ExperimentConfig parse_experiment(const nlohmann::json& document, const std::filesystem::path& file,
                                  const PluginRegistry& plugins);

/// A resolved suite: several experiments written under one output folder.
struct SuiteConfig {
  /// Suite name.
  std::string name;
  /// The file it was loaded from, as given.
  std::filesystem::path source_file;
  /// Output folder as written; default "results/<name>". Experiment e writes to output/e.name.
  std::filesystem::path output;
  /// The experiments, in file order.
  std::vector<ExperimentConfig> experiments;
};

/// Reads and resolves a suite file: a list of experiment files, or a base experiment plus
/// variants whose "override" is an RFC 7386 merge patch.
/// @throws InputError listing every problem found.
SuiteConfig load_suite(const std::filesystem::path& file, const PluginRegistry& plugins);

/// Kinds of input file.
enum class FileKind { kExperiment, kSuite, kRobot, kGenome, kCheckpoint, kUnknown };

/// The kind of a document: by its "$schema" file name when present, else by its keys.
FileKind detect_file_kind(const nlohmann::json& document);

/// Every problem of a file of any kind (experiment, suite, robot, genome or champion.json,
/// checkpoint.json); never throws for bad input. An empty result means the file is valid.
std::vector<Problem> validate_file(const std::filesystem::path& file,
                                   const PluginRegistry& plugins);

}  // namespace morphodev
