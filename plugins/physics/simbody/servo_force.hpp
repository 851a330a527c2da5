#pragma once

/// @file
/// Position servos as a Simbody mobility force with the semantics of physics.ode's joint motors.

#include <vector>

#include <Simbody.h>

namespace morphodev::simbody {

/// One servo on a one-coordinate mobilizer (Pin or Slider).
struct ServoChannel {
  /// The child body whose mobilizer is driven.
  SimTK::MobilizedBody body;
  /// Maximum torque (N m) or force (N).
  double max_effort = 0.0;
  /// Velocity gain k_v (N m s/rad or N s/m).
  double velocity_gain = 0.0;
  /// Joint speed the servo tries to reach during the current physics step.
  double target_speed = 0.0;
};

/// Applies torque = clamp(k_v * (target_speed - speed), +-max_effort) on every channel, at every
/// force evaluation. The owner sets target speeds once per physics step and must then tell the
/// integrator that Dynamics-stage results are stale.
class ServoForce final : public SimTK::Force::Custom::Implementation {
 public:
  /// Adds a channel with velocity gain k_v; returns its index.
  int add_channel(const SimTK::MobilizedBody& body, double max_effort, double velocity_gain);

  /// Sets the target speed of a channel for the coming physics step.
  void set_target_speed(int channel, double speed) {
    channels_[static_cast<size_t>(channel)].target_speed = speed;
  }

  /// The channels, in the order added.
  const std::vector<ServoChannel>& channels() const { return channels_; }

  /// Simbody callback: adds the servo torques to the mobility forces.
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;

  /// Simbody callback: servos store no energy.
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  std::vector<ServoChannel> channels_;
};

}  // namespace morphodev::simbody
