#pragma once

/// @file
/// One running Simbody simulation of one robot.

#include <memory>
#include <vector>

#include <Simbody.h>

#include "implicit_euler.hpp"
#include "morphodev/physics.hpp"
#include "morphodev/robot_instance.hpp"
#include "simbody_model.hpp"
#include "simbody_parameters.hpp"

namespace morphodev::simbody {

/// A Simulation backed by its own MultibodySystem, State and Integrator (nothing shared).
class SimbodySimulation final : public Simulation {
 public:
  /// Builds the robot at its start pose.
  /// @throws std::invalid_argument when the robot cannot be built or the step is not positive.
  SimbodySimulation(const RobotInstance& robot, const PhysicsSettings& settings,
                    const SimbodyParameters& params);

  /// Sets the servo targets of the controlled joints.
  /// @throws std::invalid_argument when the count differs from robot.controlled.size().
  void set_targets(const std::vector<double>& targets) override;

  /// Advances exactly one physics step; a no-op once the state is not sane.
  void step() override;

  /// The state after the last step.
  const Observation& observe() override { return observation_; }

  /// Number of contact spheres in the model (for tests and benchmarks).
  int contact_spheres() const { return model_->contact_spheres; }

 private:
  void update_servo_speeds();
  void advance(double end);
  void update_observation();
  const SimTK::State& state() const { return implicit_ ? state_ : integrator_->getState(); }

  RobotInstance robot_;
  PhysicsSettings settings_;
  SimbodyParameters params_;
  std::unique_ptr<SimbodyModel> model_;
  std::unique_ptr<SimTK::Integrator> integrator_;  // Simbody's integrators, or
  std::unique_ptr<ImplicitEuler> implicit_;        // the linearly implicit Euler on state_
  SimTK::State state_;
  std::vector<double> targets_;  // per RobotInstance joint, relative to the start pose
  long long steps_ = 0;
  Observation observation_;
};

}  // namespace morphodev::simbody
