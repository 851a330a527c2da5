#pragma once

/// @file
/// The development plugin interface: the morphology as a function of developmental time.

#include <map>
#include <string>

#include "morphodev/plugin_base.hpp"

namespace morphodev {

/// Developmental time: where in the run and where in the evaluation we are.
struct DevelopmentClock {
  /// Current generation, from 0.
  int generation = 0;
  /// Number of generations of the run.
  int total_generations = 1;
  /// Seconds since the start of the current evaluation (0 when the morphology is set up).
  double time_in_evaluation = 0.0;
};

/// Values of named morphology parameters of the robot, for example {"leg_extension": 0.0375}.
/// A parameter not named keeps the robot file's default.
using MorphologyParameters = std::map<std::string, double>;

/// A development strategy. at() must be callable from several threads at once.
class DevelopmentStrategy : public PluginBase {
 public:
  /// The morphology at the given developmental time.
  virtual MorphologyParameters at(const DevelopmentClock& clock) const = 0;

  /// Whether at() depends on time_in_evaluation (ontogenetic development). When false the core
  /// sets the morphology up once per evaluation.
  virtual bool changes_within_evaluation() const { return false; }
};

/// Plugin kind tag used by the registration macro.
template <>
struct PluginKindOf<DevelopmentStrategy> {
  /// The kind of every class derived from DevelopmentStrategy.
  static constexpr PluginKind value = PluginKind::kDevelopment;
};

}  // namespace morphodev
