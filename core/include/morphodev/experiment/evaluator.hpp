#pragma once

/// @file
/// One evaluation: a genome's network drives the robot in the physics backend for the
/// evaluation's duration, and the fitness plugin scores it.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "morphodev/development.hpp"
#include "morphodev/experiment/config.hpp"
#include "morphodev/fitness.hpp"
#include "morphodev/neat/genome.hpp"
#include "morphodev/physics.hpp"
#include "morphodev/plugin_registry.hpp"
#include "morphodev/robot_instance.hpp"

namespace morphodev {

namespace detail {
class Watchdog;
class FailureLog;
}  // namespace detail

/// The outcome of one evaluation.
struct EvaluationResult {
  /// The fitness plugin's value, or EvaluationConfig's floor when the physics blew up.
  double fitness = 0.0;
  /// False when the simulation became numerically broken; the fitness is then the floor.
  bool sane = true;
  /// Physics steps taken.
  std::int64_t physics_steps = 0;
  /// Why the evaluation failed (a plugin threw, or its fitness was not finite); empty otherwise.
  std::string failure;
};

/// Receives the state after every control step, for trajectories and pictures.
class EvaluationObserver {
 public:
  virtual ~EvaluationObserver() = default;
  /// Called with the start state (control step -1) and after every control step.
  virtual void on_observation(const RobotInstance& robot, const Observation& observation) = 0;
  /// Called with the joint targets set at every control step, in controlled-joint order.
  virtual void on_targets(const std::vector<double>& targets) { (void)targets; }
};

/// Evaluates genomes under one experiment's physics, development, fitness and controller.
/// Thread-safe: evaluate() may run concurrently on many threads.
class Evaluator {
 public:
  /// Creates the experiment's plugin objects.
  /// @throws PluginError when a plugin cannot be created.
  Evaluator(const ExperimentConfig& config, const PluginRegistry& plugins);

  /// The morphology the development strategy gives at a generation.
  MorphologyParameters morphology_at(int generation) const;

  /// The robot resolved for a morphology (values not named take the robot's defaults).
  RobotInstance robot_for(const MorphologyParameters& morphology) const;

  /// The robot at a generation: robot_for(morphology_at(generation)).
  RobotInstance robot_at(int generation) const { return robot_for(morphology_at(generation)); }

  /// The joint targets the genome's network sets at every control step, step after step
  /// (control steps x the robot's controlled joints). The controller is open-loop (its inputs
  /// are a sine of the control step and a bias), so these are a function of the genome and the
  /// robot's target ranges alone, and an evaluation is a function of them and the body.
  /// @throws std::invalid_argument when the network's inputs or outputs do not fit the robot.
  std::vector<double> control_targets(const neat::Genome& genome, const RobotInstance& robot) const;

  /// Runs one evaluation of the genome on the robot.
  EvaluationResult evaluate(const neat::Genome& genome, const RobotInstance& robot,
                            EvaluationObserver* observer = nullptr) const;

  /// As evaluate(), for the runner: an exception from a plugin or a non-finite fitness becomes
  /// a failed evaluation (fitness floor, sane false, `failure` set) whose message is shown once
  /// on stderr; with a time limit, an evaluation that does not return ends the process.
  EvaluationResult evaluate_guarded(const neat::Genome& genome, const RobotInstance& robot) const;

  /// Wall-clock seconds one evaluate_guarded() may take before the process ends with exit code
  /// 3 (a hung plugin cannot be stopped inside its thread); 0: no limit.
  void set_time_limit(double seconds);

  /// Same, with another physics backend (for backend comparisons).
  EvaluationResult evaluate_with(const PhysicsBackend& physics, const neat::Genome& genome,
                                 const RobotInstance& robot,
                                 EvaluationObserver* observer = nullptr) const;

  /// The experiment this evaluator runs.
  const ExperimentConfig& config() const { return config_; }

  /// The physics backend in use.
  const PhysicsBackend& physics() const { return *physics_; }

 private:
  ExperimentConfig config_;
  const PluginRegistry* plugins_;
  std::shared_ptr<PhysicsBackend> physics_;
  std::shared_ptr<DevelopmentStrategy> development_;
  int physics_steps_per_control_ = 0;
  int control_steps_ = 0;
  std::shared_ptr<detail::Watchdog> watchdog_;
  std::shared_ptr<detail::FailureLog> failures_;
};

}  // namespace morphodev
