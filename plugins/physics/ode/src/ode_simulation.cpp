#include "ode_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "morphodev/rotation.hpp"
#include "ode_model.hpp"
#include "ode_runtime.hpp"

namespace morphodev::ode {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// x wrapped into [-pi, pi).
double wrap_angle(double x) {
  return x - 2.0 * kPi * std::floor((x + kPi) / (2.0 * kPi));
}

bool finite3(const Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

double norm3(const Vec3& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

[[noreturn]] void refuse(const std::string& what) {
  throw std::invalid_argument("physics.ode: " + what);
}

// Checks the robot and returns a copy with unit quaternions and unit axes.
RobotInstance checked_robot(const RobotInstance& robot) {
  RobotInstance r = robot;
  if (r.bodies.empty()) refuse("robot '" + r.name + "' has no bodies");
  const int n = static_cast<int>(r.bodies.size());
  for (BodyInstance& body : r.bodies) {
    const std::string where = "body '" + body.name + "': ";
    if (!(std::isfinite(body.mass) && body.mass > 0.0)) refuse(where + "mass must be > 0");
    for (double s : body.size) {
      if (!(std::isfinite(s) && s > 0.0)) refuse(where + "every size must be > 0");
    }
    if (!finite3(body.pose.position)) refuse(where + "position must be finite");
    Quaternion& q = body.pose.orientation;
    const double qn = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    if (!(std::isfinite(qn) && qn > 1e-12)) refuse(where + "orientation must be a quaternion");
    for (double& c : q) c /= qn;
  }
  for (JointInstance& joint : r.joints) {
    const std::string where = "joint '" + joint.name + "': ";
    if (joint.parent < 0 || joint.parent >= n || joint.child < 0 || joint.child >= n ||
        joint.parent == joint.child) {
      refuse(where + "parent and child must be two different body indices");
    }
    if (!finite3(joint.anchor)) refuse(where + "anchor must be finite");
    const double an = norm3(joint.axis);
    if (!(std::isfinite(an) && an > 1e-12)) refuse(where + "axis must be a non-zero vector");
    for (double& c : joint.axis) c /= an;
    if (std::isnan(joint.lower) || std::isnan(joint.upper) || joint.lower > joint.upper) {
      refuse(where + "lower limit must not exceed upper limit");
    }
    const ServoInstance& s = joint.servo;
    if (!(std::isfinite(s.gain) && s.gain >= 0.0 && std::isfinite(s.max_effort) &&
          s.max_effort >= 0.0 && s.max_speed >= 0.0 && !std::isnan(s.max_speed))) {
      refuse(where + "servo gain, max_effort and max_speed must be >= 0");
    }
  }
  for (const TargetRange& c : r.controlled) {
    if (c.joint < 0 || c.joint >= static_cast<int>(r.joints.size())) {
      refuse("controlled joint index " + std::to_string(c.joint) + " is not a joint");
    }
  }
  if (r.tracked_point.body < 0 || r.tracked_point.body >= n) {
    refuse("tracked point body index is not a body");
  }
  return r;
}

}  // namespace

OdeSimulation::OdeSimulation(const RobotInstance& robot, const PhysicsSettings& settings,
                             const OdeParameters& parameters)
    : Simulation(robot, settings),
      robot_(checked_robot(robot)),
      settings_(settings),
      parameters_(parameters) {
  if (!(std::isfinite(settings.step) && settings.step > 0.0)) refuse("step must be > 0");
  if (!std::isfinite(settings.gravity)) refuse("gravity must be finite");
  prepare_thread();
  groups_ = group_bodies(robot_, parameters_.merge_locked_joints);
  for (size_t j = 0; j < robot_.joints.size(); ++j) {  // before any ODE object exists
    const JointInstance& joint = robot_.joints[j];
    if (!groups_.merged_joint[j] && groups_.members[static_cast<size_t>(joint.parent)].group ==
                                        groups_.members[static_cast<size_t>(joint.child)].group) {
      refuse("joint '" + joint.name + "' closes a loop through locked joints");
    }
  }

  world_ = dWorldCreate();
  threading_ = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world_, dThreadingImplementationGetFunctions(threading_),
                                       threading_);
  configure_world(world_, parameters_, settings_.gravity);
  robot_space_ = dSimpleSpaceCreate(nullptr);  // insertion-ordered: deterministic pairs
  ground_ = dCreatePlane(nullptr, 0.0, 0.0, 1.0, 0.0);
  contact_group_ = dJointGroupCreate(0);
  contact_buffer_.resize(static_cast<size_t>(parameters_.max_contacts));
  surface_.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  surface_.mu = parameters_.friction;
  surface_.soft_erp = parameters_.contact_erp;
  surface_.soft_cfm = parameters_.contact_cfm;

  build_bodies();
  build_joints();
  start();
}

OdeSimulation::~OdeSimulation() {
  prepare_thread();
  if (contact_group_ != nullptr) dJointGroupDestroy(contact_group_);
  if (robot_space_ != nullptr) dSpaceDestroy(robot_space_);  // and its geoms
  if (ground_ != nullptr) dGeomDestroy(ground_);
  if (world_ != nullptr) {
    dWorldSetStepThreadingImplementation(world_, nullptr, nullptr);
    dWorldDestroy(world_);  // and its bodies and joints
  }
  if (threading_ != nullptr) dThreadingFreeImplementation(threading_);
}

void OdeSimulation::build_bodies() {
  ode_bodies_ = create_bodies(world_, robot_, groups_);
  std::vector<int> body_of_geom;
  create_geoms(robot_space_, robot_, groups_, ode_bodies_, body_of_geom);
  for (int b : body_of_geom) {
    geom_info_.push_back(GeomInfo{b, robot_.bodies[static_cast<size_t>(b)].collides_with_ground});
  }
}

void OdeSimulation::build_joints() {
  ode_joints_ = create_joints(world_, robot_, groups_, ode_bodies_);
  const auto make_servo = [&](size_t j) {
    const JointInstance& joint = robot_.joints[j];
    Servo servo;
    servo.index = j;
    if (!joint.locked) {
      servo.joint = ode_joints_[j];
      servo.hinge = joint.type == JointType::kRevolute;
      servo.cyclic = servo.hinge && joint.cyclic;
      servo.gain = joint.servo.gain;
      servo.max_speed = joint.servo.max_speed;
      if (servo.hinge) {
        dJointSetHingeParam(servo.joint, dParamFMax, joint.servo.max_effort);
      } else {
        dJointSetSliderParam(servo.joint, dParamFMax, joint.servo.max_effort);
      }
    }
    return servo;
  };
  for (const TargetRange& c : robot_.controlled) servos_.push_back(make_servo(size_t(c.joint)));
  turns_of_joint_.assign(robot_.joints.size(), -1);
  for (size_t j = 0; j < robot_.joints.size(); ++j) {
    const JointInstance& joint = robot_.joints[j];
    if (joint.held && !joint.locked) held_.push_back(make_servo(j));
    if (joint.cyclic && !joint.locked && joint.type == JointType::kRevolute) {
      turns_of_joint_[j] = static_cast<int>(turns_.size());
      turns_.push_back(Turns{j, dJointGetHingeAngle(ode_joints_[j]), 0.0});
    }
  }
}

void OdeSimulation::drive(const Servo& servo) {
  if (servo.joint == nullptr) return;
  double error = servo.target - joint_position(servo.index);
  if (servo.cyclic) error = wrap_angle(error);  // the shorter way round
  const double speed = std::clamp(servo.gain * error, -servo.max_speed, servo.max_speed);
  if (servo.hinge) {
    dJointSetHingeParam(servo.joint, dParamVel, speed);
  } else {
    dJointSetSliderParam(servo.joint, dParamVel, speed);
  }
}

void OdeSimulation::track_turns() {
  for (Turns& t : turns_) {
    const double raw = dJointGetHingeAngle(ode_joints_[t.index]);
    t.angle += wrap_angle(raw - t.last_raw);
    t.last_raw = raw;
  }
}

void OdeSimulation::do_set_targets(const std::vector<double>& targets) {
  for (size_t k = 0; k < targets.size(); ++k) servos_[k].target = targets[k];
}

bool OdeSimulation::do_step() {
  prepare_thread();
  for (const Servo& servo : servos_) drive(servo);
  for (const Servo& servo : held_) drive(servo);
  collide();
  {
    RandomScope random(random_state_);
    if (parameters_.direct_solver) {
      dWorldStep(world_, settings_.step);
    } else {
      dWorldQuickStep(world_, settings_.step);
    }
  }
  dJointGroupEmpty(contact_group_);
  track_turns();
  return true;
}

void OdeSimulation::collide() {
  dSpaceCollide2(reinterpret_cast<dGeomID>(robot_space_), ground_, this, &near_ground);
  if (robot_.self_collision) dSpaceCollide(robot_space_, this, &near_self);
}

void OdeSimulation::near_ground(void* data, dGeomID a, dGeomID b) {
  auto* self = static_cast<OdeSimulation*>(data);
  const dGeomID robot_geom = a == self->ground_ ? b : a;
  const auto index = reinterpret_cast<std::uintptr_t>(dGeomGetData(robot_geom));
  if (!self->geom_info_[index].collides_with_ground) return;
  self->add_contacts(a, b);
}

void OdeSimulation::near_self(void* data, dGeomID a, dGeomID b) {
  auto* self = static_cast<OdeSimulation*>(data);
  if (dGeomGetBody(a) == dGeomGetBody(b)) return;  // merged into one ODE body
  const auto ia = reinterpret_cast<std::uintptr_t>(dGeomGetData(a));
  const auto ib = reinterpret_cast<std::uintptr_t>(dGeomGetData(b));
  if (!bodies_collide(self->robot_, self->geom_info_[ia].body, self->geom_info_[ib].body)) return;
  self->add_contacts(a, b);
}

void OdeSimulation::add_contacts(dGeomID a, dGeomID b) {
  const int n =
      dCollide(a, b, parameters_.max_contacts, &contact_buffer_[0].geom, sizeof(dContact));
  for (int i = 0; i < n; ++i) {
    dContact& contact = contact_buffer_[static_cast<size_t>(i)];
    contact.surface = surface_;
    dJointID joint = dJointCreateContact(world_, contact_group_, &contact);
    dJointAttach(joint, dGeomGetBody(contact.geom.g1), dGeomGetBody(contact.geom.g2));
  }
}

double OdeSimulation::joint_position(size_t joint) const {
  dJointID id = ode_joints_[joint];
  if (id == nullptr || robot_.joints[joint].locked) return 0.0;
  if (turns_of_joint_[joint] >= 0) {
    // track_turns() read the raw angle after the last step (or at construction) and nothing
    // moved since, so the continuous angle is the accumulated one.
    return turns_[static_cast<size_t>(turns_of_joint_[joint])].angle;
  }
  return robot_.joints[joint].type == JointType::kRevolute ? dJointGetHingeAngle(id)
                                                           : dJointGetSliderPosition(id);
}

void OdeSimulation::do_observe(Observation& observation) {
  for (size_t b = 0; b < robot_.bodies.size(); ++b) {
    const GroupMember& member = groups_.members[b];
    dBodyID body = ode_bodies_[static_cast<size_t>(member.group)];
    const dReal* p = dBodyGetPosition(body);
    const dReal* q = dBodyGetQuaternion(body);
    const dReal* v = dBodyGetLinearVel(body);
    const dReal* w = dBodyGetAngularVel(body);
    BodyState& state = observation.bodies[b];
    state.angular_velocity = {w[0], w[1], w[2]};
    if (member.is_frame) {
      state.pose.position = {p[0], p[1], p[2]};
      state.pose.orientation = {q[0], q[1], q[2], q[3]};
      state.linear_velocity = {v[0], v[1], v[2]};
      continue;
    }
    const dReal* r = dBodyGetRotation(body);  // 3x4, row-major
    const Vec3& o = member.offset;
    const Vec3 d{r[0] * o[0] + r[1] * o[1] + r[2] * o[2], r[4] * o[0] + r[5] * o[1] + r[6] * o[2],
                 r[8] * o[0] + r[9] * o[1] + r[10] * o[2]};
    state.pose.position = {p[0] + d[0], p[1] + d[1], p[2] + d[2]};
    state.pose.orientation = multiply({q[0], q[1], q[2], q[3]}, member.rotation);
    state.linear_velocity = {v[0] + w[1] * d[2] - w[2] * d[1], v[1] + w[2] * d[0] - w[0] * d[2],
                             v[2] + w[0] * d[1] - w[1] * d[0]};
  }
  for (size_t j = 0; j < robot_.joints.size(); ++j) {
    observation.joint_positions[j] = joint_position(j);
  }
}

}  // namespace morphodev::ode
