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

  /// Number of contact spheres in the model (for tests and benchmarks).
  int contact_spheres() const { return model_->contact_spheres; }

 private:
  /// Stores the servo targets of the controlled joints.
  void do_set_targets(const std::vector<double>& targets) override;
  /// Advances exactly one physics step; false when the integrator fails.
  bool do_step() override;
  /// Every robot body's state from its mobilized body.
  void do_observe(Observation& observation) override;

  void update_servo_speeds();
  void advance(double end);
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
};

}  // namespace morphodev::simbody
