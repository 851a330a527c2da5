#pragma once

/// @file
/// One MuJoCo model and data simulating one robot on a ground plane.

#include <cstdint>
#include <memory>
#include <vector>

#include <mujoco/mujoco.h>

#include "morphodev/physics.hpp"
#include "morphodev/robot_instance.hpp"
#include "mujoco_model.hpp"
#include "mujoco_parameters.hpp"

namespace morphodev::mujoco {

/// A Simulation on MuJoCo: its own data on a model it only reads; any number of them may run
/// on different threads at once.
class MujocoSimulation final : public Simulation {
 public:
  /// Simulates `robot` from its start pose on `model`, compiled from robot_mjcf(robot, ...).
  MujocoSimulation(const RobotInstance& robot, const PhysicsSettings& settings,
                   std::shared_ptr<const mjModel> model, double servo_velocity_gain);
  ~MujocoSimulation() override;
  MujocoSimulation(const MujocoSimulation&) = delete;
  MujocoSimulation& operator=(const MujocoSimulation&) = delete;

  /// Sets the servo targets; a non-finite target marks the state insane.
  void set_targets(const std::vector<double>& targets) override;
  /// One physics step: servo forces, then mj_step2 and mj_step1 (so the data describe the
  /// new state). Does nothing once insane.
  void step() override;
  /// The state after the last step, computed lazily once per step.
  const Observation& observe() override;

 private:
  struct Servo {
    int qpos = 0;
    int dof = -1;  // -1: locked
    double gain = 0.0;
    double max_speed = 0.0;
    double max_effort = 0.0;
    double target = 0.0;
  };

  void check_sanity();

  RobotInstance robot_;
  PhysicsSettings settings_;
  double velocity_gain_;
  std::shared_ptr<const mjModel> model_;
  mjData* data_ = nullptr;
  std::vector<int> body_ids_;    // MuJoCo body id per robot body
  std::vector<int> joint_qpos_;  // qpos address per robot joint, -1 when locked
  std::vector<Servo> servos_;    // one per controlled joint, in controller order
  std::vector<mjtNum> unit_;     // scratch vector of nv
  std::int64_t steps_ = 0;
  Observation observation_;
  bool observation_stale_ = true;
  bool sane_ = true;
};

}  // namespace morphodev::mujoco
