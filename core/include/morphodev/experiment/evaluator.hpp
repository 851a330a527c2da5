#pragma once

/// @file
/// One evaluation: a genome's network drives the robot in the physics backend for the
/// evaluation's duration, and the fitness plugin scores it.

#include <cstdint>
#include <memory>

#include "morphodev/development.hpp"
#include "morphodev/experiment/config.hpp"
#include "morphodev/fitness.hpp"
#include "morphodev/neat/genome.hpp"
#include "morphodev/physics.hpp"
#include "morphodev/plugin_registry.hpp"
#include "morphodev/robot_instance.hpp"

namespace morphodev {

/// The outcome of one evaluation.
struct EvaluationResult {
  /// The fitness plugin's value, or EvaluationConfig's floor when the physics blew up.
  double fitness = 0.0;
  /// False when the simulation became numerically broken; the fitness is then the floor.
  bool sane = true;
  /// Physics steps taken.
  std::int64_t physics_steps = 0;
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

  /// Runs one evaluation of the genome on the robot.
  EvaluationResult evaluate(const neat::Genome& genome, const RobotInstance& robot,
                            EvaluationObserver* observer = nullptr) const;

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
};

}  // namespace morphodev
