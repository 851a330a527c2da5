#include "morphodev/experiment/evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "morphodev/neat/network.hpp"
#include "evaluation_guard.hpp"

namespace morphodev {

Evaluator::Evaluator(const ExperimentConfig& config, const PluginRegistry& plugins)
    : config_(config), plugins_(&plugins), failures_(std::make_shared<detail::FailureLog>()) {
  physics_ = plugins.create<PhysicsBackend>(config.physics.plugin, config.physics.params);
  development_ =
      plugins.create<DevelopmentStrategy>(config.development.plugin, config.development.params);
  const double step = config.evaluation.physics_step;
  physics_steps_per_control_ =
      static_cast<int>(std::lround(config.controller.control_period / step));
  control_steps_ =
      static_cast<int>(std::lround(config.evaluation.duration / config.controller.control_period));
  if (physics_steps_per_control_ < 1 || control_steps_ < 1) {
    throw std::invalid_argument("control period and duration must cover at least one step");
  }
  if (development_->changes_within_evaluation()) {
    throw PluginError("development plugin \"" + config.development.plugin +
                      "\" changes the body within an evaluation, which this core does not "
                      "support yet");
  }
}

MorphologyParameters Evaluator::morphology_at(int generation) const {
  DevelopmentClock clock;
  clock.generation = generation;
  clock.total_generations = config_.generations;
  clock.time_in_evaluation = 0.0;
  return development_->at(clock);
}

RobotInstance Evaluator::robot_for(const MorphologyParameters& morphology) const {
  return config_.robot->resolve(morphology);
}

EvaluationResult Evaluator::evaluate(const neat::Genome& genome, const RobotInstance& robot,
                                     EvaluationObserver* observer) const {
  return evaluate_with(*physics_, genome, robot, observer);
}

std::vector<double> Evaluator::control_targets(const neat::Genome& genome,
                                               const RobotInstance& robot) const {
  const ControllerConfig& controller = config_.controller;
  neat::Network network(genome, config_.neat.neuron_bias_in_activation);
  const std::size_t outputs = robot.controlled.size();
  if (network.num_outputs() != outputs || network.num_inputs() != 2) {
    throw std::invalid_argument("the genome has " + std::to_string(network.num_inputs()) +
                                " inputs and " + std::to_string(network.num_outputs()) +
                                " outputs; the controller needs 2 inputs (sine, bias) and " +
                                std::to_string(outputs) + " outputs");
  }
  std::vector<double> targets(outputs * static_cast<std::size_t>(control_steps_));
  double inputs[2] = {0.0, controller.bias};
  for (int k = 0; k < control_steps_; ++k) {
    if (controller.flush_per_step) network.flush();
    inputs[0] = controller.input_amplitude * std::sin(controller.input_phase_step * k);
    network.set_inputs(inputs, 2);
    for (int a = 0; a < controller.activations_per_step; ++a) network.activate();
    const double* out = network.outputs();
    for (std::size_t j = 0; j < outputs; ++j) {
      const TargetRange& range = robot.controlled[j];
      targets[k * outputs + j] = range.lower + out[j] * (range.upper - range.lower);
    }
  }
  return targets;
}

EvaluationResult Evaluator::evaluate_with(const PhysicsBackend& physics,
                                          const neat::Genome& genome, const RobotInstance& robot,
                                          EvaluationObserver* observer) const {
  const std::vector<double> sequence = control_targets(genome, robot);
  PhysicsSettings settings;
  settings.step = config_.evaluation.physics_step;
  std::unique_ptr<Simulation> simulation = physics.create(robot, settings);
  std::shared_ptr<FitnessFunction> fitness =
      plugins_->create<FitnessFunction>(config_.fitness.plugin, config_.fitness.params);
  const std::size_t outputs = robot.controlled.size();
  std::vector<double> targets(outputs, 0.0);

  EvaluationResult result;
  const Observation& first = simulation->observe();
  fitness->reset(robot, first);
  if (observer != nullptr) observer->on_observation(robot, first);
  const int warmup_steps =
      static_cast<int>(std::lround(config_.evaluation.warmup / settings.step));
  if (warmup_steps > 0) {  // the start pose held before control begins
    simulation->set_targets(targets);
    for (int s = 0; s < warmup_steps; ++s) simulation->step();
    result.physics_steps += warmup_steps;
  }
  for (int k = 0; k < control_steps_; ++k) {
    std::copy_n(sequence.begin() + k * outputs, outputs, targets.begin());
    simulation->set_targets(targets);
    if (observer != nullptr) observer->on_targets(targets);
    for (int s = 0; s < physics_steps_per_control_; ++s) simulation->step();
    result.physics_steps += physics_steps_per_control_;
    const Observation& observation = simulation->observe();
    if (!observation.sane) {
      result.sane = false;
      break;
    }
    fitness->observe(observation);
    if (observer != nullptr) observer->on_observation(robot, observation);
  }
  const double value = fitness->value();
  result.fitness = result.sane && std::isfinite(value) ? value : config_.evaluation.fitness_floor;
  if (!std::isfinite(value)) {
    result.sane = false;
    result.failure = "fitness plugin \"" + config_.fitness.plugin + "\" returned " +
                     std::to_string(value);
  }
  return result;
}

}  // namespace morphodev
