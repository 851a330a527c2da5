#pragma once

/// @file
/// The robot model: a robot file (schemas/robot.schema.json) checked and kept in memory, and
/// its resolution with a set of morphology parameter values into a concrete RobotInstance.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphodev/development.hpp"
#include "morphodev/errors.hpp"
#include "morphodev/robot_instance.hpp"

namespace morphodev {

/// What a morphology parameter changes when it takes a value v.
struct MorphologyEffect {
  /// The kinds of change.
  enum class Kind {
    /// v is the locked position of each named (locked) joint: the child subtree moves by v
    /// along a prismatic joint's axis, or turns by v about a revolute joint's axis.
    kLockedPosition,
    /// factor * v is added to the robot's start height.
    kStartHeight,
    /// The target range of each named controlled joint is [lower * v, upper * v], clamped to
    /// the joint's limits.
    kTargetRangeScale,
  };
  /// What changes.
  Kind kind = Kind::kLockedPosition;
  /// The joints concerned (kLockedPosition, kTargetRangeScale).
  std::vector<std::string> joints;
  /// Multiplier of the value (kStartHeight).
  double factor = 1.0;
};

/// A named morphology parameter of a robot.
struct MorphologyParameterSpec {
  /// Name used by development strategies, for example "leg_extension".
  std::string name;
  /// Value when a strategy does not set it.
  double default_value = 0.0;
  /// Smallest allowed value.
  double min = 0.0;
  /// Largest allowed value.
  double max = 0.0;
  /// Unit, for example "m" or "1".
  std::string unit;
  /// What the parameter means.
  std::string description;
  /// What it changes, applied in order.
  std::vector<MorphologyEffect> effects;
};

/// A checked robot file. Cheap to copy (the data is shared and immutable); thread-safe.
class RobotModel {
 public:
  /// Reads, validates (schema and semantic checks) and keeps a robot file.
  /// @throws InputError listing every problem found.
  static RobotModel load(const std::filesystem::path& file);

  /// Validates and keeps a robot document; `file` names it in messages.
  /// @throws InputError listing every problem found.
  static RobotModel from_json(const nlohmann::json& document, const std::string& file);

  /// Every problem of a robot document (schema, then semantic checks when the schema passes).
  static std::vector<Problem> check(const nlohmann::json& document, const std::string& file);

  /// The concrete robot for these values; parameters not named take their defaults. World
  /// coordinates at the start pose: frame positions moved by locked joints, raised by the start
  /// height. Body 0 is the root body.
  /// @throws InputError for an unknown parameter name or a value outside its range.
  RobotInstance resolve(const MorphologyParameters& values) const;

  /// The robot's morphology parameters, in file order.
  const std::vector<MorphologyParameterSpec>& morphology_parameters() const;

  /// The default value of every morphology parameter.
  MorphologyParameters defaults() const;

  /// The robot's name.
  const std::string& name() const;

  /// The robot document as loaded.
  const nlohmann::json& document() const;

  /// The file it came from, as given (empty for from_json with an empty name).
  const std::string& file() const;

  /// Opaque parsed robot; defined in core/src/robot.
  struct Data;

 private:
  explicit RobotModel(std::shared_ptr<const Data> data) : data_(std::move(data)) {}
  std::shared_ptr<const Data> data_;
};

}  // namespace morphodev
