#pragma once

/// @file
/// A linearly implicit Euler step for the Simbody model: the stiff parts (servo velocity gain,
/// contact stiffness, damping and friction, joint limit stops) are treated implicitly, so one
/// 5 ms step stays stable where explicit integrators need sub-millisecond steps.

#include <vector>

#include <Simbody.h>
#include <Eigen/Dense>

#include "contact_force.hpp"
#include "simbody_model.hpp"

namespace morphodev::simbody {

/// Advances a model's state: (M + h D + h^2 K) du = h M udot - h^2 K u, u += du,
/// q += h N(q) u, quaternions normalised. D and K are the local damping and stiffness of the
/// stiff forces; udot is Simbody's forward dynamics with every force.
class ImplicitEuler {
 public:
  /// Steps the given model; the model must outlive this object.
  explicit ImplicitEuler(const SimbodyModel& model) : model_(model) {}

  /// Advances the state by h seconds. @throws std::runtime_error when the step fails.
  void step(SimTK::State& state, double h);

 private:
  Eigen::VectorXd solve_with_servos(double h);

  const SimbodyModel& model_;
  std::vector<int> servo_index_;
  std::vector<double> servo_torque_;
  std::vector<int> saturated_;  // 0 implicit, +1 / -1 held at +-max_effort
  Eigen::MatrixXd servo_a_;
  Eigen::VectorXd servo_rhs_;
  SimTK::Matrix mass_;
  SimTK::Matrix jacobian_;
  SimTK::Vector qdot_;
  SimTK::Vector u_;
  SimTK::Array_<SimTK::MobilizedBodyIndex> contact_bodies_;
  SimTK::Array_<SimTK::Vec3> contact_stations_;
  std::vector<ContactJacobian> contacts_;
  Eigen::MatrixXd a_;
  Eigen::VectorXd rhs_;
  Eigen::VectorXd u0_;
  Eigen::VectorXd udot_;
  Eigen::VectorXd weights_;
  Eigen::LDLT<Eigen::MatrixXd> solver_;
};

}  // namespace morphodev::simbody
