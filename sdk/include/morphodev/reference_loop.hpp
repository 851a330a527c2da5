#pragma once

/// @file
/// An optional interface of a physics backend: its bare reference loop. A backend that offers
/// one also derives from ReferenceLoop; `morphodev bench physics` finds it with dynamic_cast
/// on the backend object and times it against the engine's evaluation of the same robot.

#include <string>
#include <vector>

#include "morphodev/geometry.hpp"
#include "morphodev/physics.hpp"
#include "morphodev/robot_instance.hpp"

namespace morphodev {

/// What one reference evaluation replays: the targets an engine evaluation set.
struct ReferenceRun {
  /// The core's physics settings of the evaluation.
  PhysicsSettings settings;
  /// Steps at zero targets before the first control step (the evaluation's warm-up).
  int warmup_steps = 0;
  /// Physics steps per control step.
  int steps_per_control = 1;
  /// The controlled joints' targets of every control step, in RobotInstance::controlled order.
  std::vector<std::vector<double>> targets;
};

/// One evaluation written as straight calls into the backend's engine (no Simulation object,
/// no virtual calls per step, no observations or checks): the same bodies, joints, servos,
/// contacts and parameters as the backend's simulations, so its speed is the limit for the
/// engine and its trajectory is the backend's, bit for bit.
class ReferenceLoop {
 public:
  virtual ~ReferenceLoop() = default;

  /// One line naming the loop, for example "bare ODE loop".
  virtual std::string reference_name() const = 0;

  /// Runs one evaluation on the calling thread (any number may run at once) and returns the
  /// final world position of body 0's centre, as the backend's observation reports it.
  virtual Vec3 run_reference(const RobotInstance& robot, const ReferenceRun& run) const = 0;
};

}  // namespace morphodev
