#pragma once

/// @file
/// One MuJoCo data simulating one robot on a ground plane.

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
                   std::shared_ptr<const mjModel> model, const MujocoParameters& parameters);
  ~MujocoSimulation() override;
  MujocoSimulation(const MujocoSimulation&) = delete;
  MujocoSimulation& operator=(const MujocoSimulation&) = delete;

 private:
  struct Servo {
    int qpos = 0;
    int dof = -1;  // -1: locked
    bool cyclic = false;
    double velocity_gain = 0.0;  // k_v
    double gain = 0.0;
    double max_speed = 0.0;
    double max_effort = 0.0;
    double target = 0.0;
  };

  /// Stores the servo targets.
  void do_set_targets(const std::vector<double>& targets) override;
  /// Servo forces, then mj_step2 and mj_step1 (so the data describe the new state); false
  /// when MuJoCo reset its data or dropped contacts.
  bool do_step() override;
  /// Every body's pose and velocity, every joint's position.
  void do_observe(Observation& observation) override;
  /// The servo law's target speed: gain x error (the shorter way if cyclic), within max_speed.
  double speed_for(const Servo& servo) const;

  double step_;
  std::shared_ptr<const mjModel> model_;
  mjData* data_ = nullptr;
  std::vector<int> body_ids_;    // MuJoCo body id per robot body
  std::vector<int> joint_qpos_;  // qpos address per robot joint, -1 when locked
  std::vector<Servo> servos_;    // one per controlled joint, in controller order
  std::vector<Servo> held_;      // one per held joint, target 0
  std::vector<mjtNum> unit_;     // scratch vector of nv
};

}  // namespace morphodev::mujoco
