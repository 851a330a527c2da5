#pragma once

/// @file
/// The fitness plugin interface: a score from the observations of one evaluation.

#include "morphodev/physics.hpp"
#include "morphodev/plugin_base.hpp"
#include "morphodev/robot_instance.hpp"

namespace morphodev {

/// A fitness function. One object per evaluation; the core creates a fresh one each time.
class FitnessFunction : public PluginBase {
 public:
  /// Starts an evaluation of the given robot at its first observation.
  virtual void reset(const RobotInstance& robot, const Observation& first) = 0;

  /// Takes the observation after a control step.
  virtual void observe(const Observation& observation) = 0;

  /// The fitness so far (higher is better).
  virtual double value() const = 0;
};

/// Plugin kind tag used by the registration macro.
template <>
struct PluginKindOf<FitnessFunction> {
  /// The kind of every class derived from FitnessFunction.
  static constexpr PluginKind value = PluginKind::kFitness;
};

}  // namespace morphodev
