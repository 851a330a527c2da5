#include "mujoco_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace morphodev::mujoco {

constexpr double kPi = 3.14159265358979323846;  // a namespace-scope const: internal linkage

MujocoSimulation::MujocoSimulation(const RobotInstance& robot, const PhysicsSettings& settings,
                                   std::shared_ptr<const mjModel> model,
                                   const MujocoParameters& parameters)
    : Simulation(robot, settings),
      step_(settings.step),
      model_(std::move(model)),
      data_(mj_makeData(model_.get())) {
  for (size_t b = 0; b < robot.bodies.size(); ++b) {
    const int id = mj_name2id(model_.get(), mjOBJ_BODY, body_name(b).c_str());
    body_ids_.push_back(id);
    const int joint = model_->body_jntadr[id];
    if (model_->body_jntnum[id] == 1 && model_->jnt_type[joint] == mjJNT_FREE) {
      const Vec3& v = robot.bodies[b].initial_velocity;  // free joint: linear velocity first
      std::copy(v.begin(), v.end(), data_->qvel + model_->jnt_dofadr[joint]);
    }
  }
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    const int id = mj_name2id(model_.get(), mjOBJ_JOINT, ("j" + std::to_string(j)).c_str());
    joint_qpos_.push_back(id < 0 ? -1 : model_->jnt_qposadr[id]);
  }
  const auto make_servo = [&](size_t j) {
    const JointInstance& joint = robot.joints[j];
    const bool hinge = joint.type == JointType::kRevolute;
    Servo servo;
    if (const int id = mj_name2id(model_.get(), mjOBJ_JOINT, ("j" + std::to_string(j)).c_str());
        id >= 0) {
      servo.qpos = model_->jnt_qposadr[id];
      servo.dof = model_->jnt_dofadr[id];
    }
    servo.cyclic = joint.cyclic && hinge;
    servo.velocity_gain =
        hinge ? parameters.servo_velocity_gain : parameters.servo_velocity_gain_linear;
    servo.gain = joint.servo.gain;
    servo.max_speed = joint.servo.max_speed;
    servo.max_effort = joint.servo.max_effort;
    return servo;
  };
  for (const TargetRange& c : robot.controlled) servos_.push_back(make_servo(size_t(c.joint)));
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    if (robot.joints[j].held && !robot.joints[j].locked) held_.push_back(make_servo(j));
  }
  unit_.assign(static_cast<size_t>(model_->nv), 0.0);
  mj_step1(model_.get(), data_);
  start();
}

double MujocoSimulation::speed_for(const Servo& s) const {
  double error = s.target - data_->qpos[s.qpos];
  if (s.cyclic) error -= 2.0 * kPi * std::floor((error + kPi) / (2.0 * kPi));  // shorter way
  return std::clamp(s.gain * error, -s.max_speed, s.max_speed);
}

MujocoSimulation::~MujocoSimulation() {
  mj_deleteData(data_);
}

void MujocoSimulation::do_set_targets(const std::vector<double>& targets) {
  for (size_t k = 0; k < targets.size(); ++k) servos_[k].target = targets[k];
}

bool MujocoSimulation::do_step() {
  // ODE's motor law: target speed from the position error, reached if max_effort allows. The
  // servo pushes with k (v* - v) plus the joint's gravity and Coriolis load (MuJoCo's qfrc_bias),
  // k = k_v I / (I + h k_v) for the joint's inertia I: an implicit velocity servo of gain k_v
  // written explicitly, which closes at most the whole speed error within one step h.
  for (const Servo& s : servos_) {
    if (s.dof < 0) continue;
    const double target_speed = speed_for(s);
    // Effective inertia of the joint with every other coordinate free: 1 / (M^-1)_jj.
    std::fill(unit_.begin(), unit_.end(), 0.0);
    unit_[static_cast<size_t>(s.dof)] = 1.0;
    mj_solveM(model_.get(), data_, unit_.data(), unit_.data(), 1);
    const double inertia = 1.0 / unit_[static_cast<size_t>(s.dof)];
    const double k = s.velocity_gain * inertia / (inertia + step_ * s.velocity_gain);
    const double force = k * (target_speed - data_->qvel[s.dof]) + data_->qfrc_bias[s.dof];
    data_->qfrc_applied[s.dof] = std::clamp(force, -s.max_effort, s.max_effort);
  }
  // A held joint's servo: k_v (v* - v), with the armature h k_v the model gives its degree of
  // freedom (so the step is the implicit one). Like ODE's motor and Simbody's servo it carries
  // the joint's whole load F, with a sag of F / (k_v gain).
  for (const Servo& s : held_) {
    if (s.dof < 0) continue;
    const double force = s.velocity_gain * (speed_for(s) - data_->qvel[s.dof]);
    data_->qfrc_applied[s.dof] = std::clamp(force, -s.max_effort, s.max_effort);
  }
  mj_step2(model_.get(), data_);
  mj_step1(model_.get(), data_);
  // MuJoCo resets the data after a bad position, velocity or acceleration, drops contacts when
  // its buffers are full, and counts a warning.
  for (int w :
       {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC, mjWARN_CONTACTFULL, mjWARN_CNSTRFULL}) {
    if (data_->warning[w].number > 0) return false;
  }
  return true;
}

void MujocoSimulation::do_observe(Observation& observation) {
  for (size_t b = 0; b < body_ids_.size(); ++b) {
    const int id = body_ids_[b];
    BodyState& state = observation.bodies[b];
    mjtNum v[6];  // angular, then linear, at the body frame, world axes
    mj_objectVelocity(model_.get(), data_, mjOBJ_BODY, id, v, 0);
    state.pose.position = {data_->xpos[3 * id], data_->xpos[3 * id + 1], data_->xpos[3 * id + 2]};
    state.pose.orientation = {data_->xquat[4 * id], data_->xquat[4 * id + 1],
                              data_->xquat[4 * id + 2], data_->xquat[4 * id + 3]};
    state.angular_velocity = {v[0], v[1], v[2]};
    state.linear_velocity = {v[3], v[4], v[5]};
  }
  for (size_t j = 0; j < joint_qpos_.size(); ++j) {
    observation.joint_positions[j] = joint_qpos_[j] < 0 ? 0.0 : data_->qpos[joint_qpos_[j]];
  }
}

}  // namespace morphodev::mujoco
