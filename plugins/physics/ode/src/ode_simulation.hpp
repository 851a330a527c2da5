#pragma once

/// @file
/// One ODE world simulating one robot on a ground plane.

#include <cstdint>
#include <vector>

#include <ode/ode.h>

#include "body_groups.hpp"
#include "morphodev/physics.hpp"
#include "morphodev/robot_instance.hpp"
#include "ode_parameters.hpp"

namespace morphodev::ode {

/// A Simulation on ODE. Owns its world, spaces and joint groups; not thread-safe, but any
/// number of them may run on different threads at once.
class OdeSimulation final : public Simulation {
 public:
  /// Builds the robot at its start pose. @throws std::invalid_argument for a robot that
  /// cannot be built (bad index, non-positive mass or size, zero axis, lower > upper).
  OdeSimulation(const RobotInstance& robot, const PhysicsSettings& settings,
                const OdeParameters& parameters);
  ~OdeSimulation() override;
  OdeSimulation(const OdeSimulation&) = delete;
  OdeSimulation& operator=(const OdeSimulation&) = delete;

 private:
  /// Stores the servo targets.
  void do_set_targets(const std::vector<double>& targets) override;
  /// One physics step: servos, collision, QuickStep.
  bool do_step() override;
  /// Every robot body's state, rebuilt from its group's ODE body.
  void do_observe(Observation& observation) override;

  struct Servo {
    dJointID joint = nullptr;
    size_t index = 0;  // robot joint
    bool hinge = true;
    bool cyclic = false;
    double gain = 0.0;
    double max_speed = 0.0;
    double target = 0.0;
  };
  /// Continuous angle of a cyclic hinge (ODE's own angle wraps at +-pi).
  struct Turns {
    size_t index = 0;  // robot joint
    double last_raw = 0.0;
    double angle = 0.0;
  };
  struct GeomInfo {
    int body = 0;
    bool collides_with_ground = true;
  };

  void build_bodies();
  void build_joints();
  void collide();
  static void near_ground(void* data, dGeomID a, dGeomID b);
  static void near_self(void* data, dGeomID a, dGeomID b);
  void add_contacts(dGeomID a, dGeomID b);
  void drive(const Servo& servo);
  void track_turns();
  double joint_position(size_t joint) const;

  RobotInstance robot_;
  PhysicsSettings settings_;
  OdeParameters parameters_;
  BodyGroups groups_;

  dWorldID world_ = nullptr;
  /// Each world steps with its own threading implementation: ODE's default one is shared by
  /// every world of the process and breaks when worlds step on several threads at once.
  dThreadingImplementationID threading_ = nullptr;
  dSpaceID robot_space_ = nullptr;
  dGeomID ground_ = nullptr;
  dJointGroupID contact_group_ = nullptr;
  std::vector<dBodyID> ode_bodies_;    // one per group
  std::vector<dJointID> ode_joints_;   // one per robot joint, null when merged
  std::vector<GeomInfo> geom_info_;    // indexed by the geom's data pointer
  std::vector<Servo> servos_;          // one per controlled joint, in controller order
  std::vector<Servo> held_;            // one per held joint, target 0
  std::vector<Turns> turns_;           // one per cyclic hinge
  std::vector<int> turns_of_joint_;    // robot joint -> index in turns_, or -1
  std::vector<dContact> contact_buffer_;
  dSurfaceParameters surface_{};

  std::uint32_t random_state_ = 0;
};

}  // namespace morphodev::ode
