#pragma once

/// @file
/// A RobotInstance as an MJCF model: the text, and the model MuJoCo compiles from it.

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <mujoco/mujoco.h>

#include "morphodev/physics.hpp"
#include "morphodev/robot_instance.hpp"
#include "mujoco_parameters.hpp"

namespace morphodev::mujoco {

/// Name of robot body i in the MJCF model ("b<i>"); joint j is "j<j>", servo k is "s<k>".
std::string body_name(size_t i);

/// The robot as MJCF: bodies nested along the joint tree (poses relative to the parent body),
/// a box geom with the body's mass per body, unlocked joints as hinges and slides (locked joints
/// weld the child to its parent), the ground plane, and
/// the options of the parameters. Bodies that no joint holds get a free joint.
/// @throws std::invalid_argument for bad body indices or a body held by two joints.
std::string robot_mjcf(const RobotInstance& robot, const PhysicsSettings& settings,
                       const MujocoParameters& parameters);

/// Frees a model with mj_deleteModel.
struct ModelDeleter {
  /// Frees the model.
  void operator()(mjModel* model) const { mj_deleteModel(model); }
};

/// An owned MuJoCo model.
using ModelPointer = std::unique_ptr<mjModel, ModelDeleter>;

/// Compiles MJCF text through MuJoCo's virtual file system (no file is written).
/// @throws std::invalid_argument with MuJoCo's message when the model does not compile.
ModelPointer compile_mjcf(const std::string& xml);

/// Compiled models by MJCF text, shared read-only by the simulations of the same robot (MuJoCo's
/// stepping never writes to the model). Thread-safe; keeps the 16 most recently added robots.
class ModelCache {
 public:
  /// The model of `xml`, compiled on first use.
  std::shared_ptr<const mjModel> get(const std::string& xml);

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const mjModel>> models_;
  std::vector<std::string> order_;  // insertion order, for eviction
};

}  // namespace morphodev::mujoco
