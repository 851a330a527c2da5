#include "ode_bare_loop.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <ode/ode.h>

#include "body_groups.hpp"
#include "ode_model.hpp"
#include "ode_runtime.hpp"

namespace morphodev::ode {

namespace {

constexpr double kPi = 3.14159265358979323846;

double wrap(double x) {
  return x - 2.0 * kPi * std::floor((x + kPi) / (2.0 * kPi));
}

struct Contacts {
  dWorldID world;
  dJointGroupID group;
  dGeomID ground;
  dSurfaceParameters surface;
  int max_contacts;
  std::vector<dContact> buffer;
  const RobotInstance* robot;
  std::vector<int> body_of_geom;  // robot body of each geom (by its data pointer)
};

void add(Contacts& c, dGeomID a, dGeomID b) {
  const int n = dCollide(a, b, c.max_contacts, &c.buffer[0].geom, sizeof(dContact));
  for (int i = 0; i < n; ++i) {
    dContact& contact = c.buffer[static_cast<size_t>(i)];
    contact.surface = c.surface;
    dJointID joint = dJointCreateContact(c.world, c.group, &contact);
    dJointAttach(joint, dGeomGetBody(contact.geom.g1), dGeomGetBody(contact.geom.g2));
  }
}

int body_of(const Contacts& c, dGeomID g) {
  return c.body_of_geom[reinterpret_cast<std::uintptr_t>(dGeomGetData(g))];
}

void near_ground(void* data, dGeomID a, dGeomID b) {
  Contacts& c = *static_cast<Contacts*>(data);
  const dGeomID robot_geom = a == c.ground ? b : a;
  if (!c.robot->bodies[static_cast<size_t>(body_of(c, robot_geom))].collides_with_ground) return;
  add(c, a, b);
}

void near_self(void* data, dGeomID a, dGeomID b) {
  Contacts& c = *static_cast<Contacts*>(data);
  if (dGeomGetBody(a) == dGeomGetBody(b)) return;
  if (!bodies_collide(*c.robot, body_of(c, a), body_of(c, b))) return;
  add(c, a, b);
}

struct Servo {
  dJointID joint;
  size_t index;  // robot joint
  bool hinge, cyclic;
  double gain, max_speed;
};

}  // namespace

Vec3 bare_evaluation(const RobotInstance& robot, const OdeParameters& p, const ReferenceRun& run) {
  const BodyGroups groups = group_bodies(robot, p.merge_locked_joints);
  dWorldID world = dWorldCreate();
  dThreadingImplementationID threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(world, dThreadingImplementationGetFunctions(threading),
                                       threading);
  configure_world(world, p, run.settings.gravity);
  dSpaceID space = dSimpleSpaceCreate(nullptr);
  Contacts c;
  c.world = world;
  c.ground = dCreatePlane(nullptr, 0.0, 0.0, 1.0, 0.0);
  c.group = dJointGroupCreate(0);
  c.surface = dSurfaceParameters{};
  c.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  c.surface.mu = p.friction;
  c.surface.soft_erp = p.contact_erp;
  c.surface.soft_cfm = p.contact_cfm;
  c.max_contacts = p.max_contacts;
  c.buffer.resize(static_cast<size_t>(p.max_contacts));
  c.robot = &robot;

  // Bodies, geoms and joints as the plugin builds them.
  const std::vector<dBodyID> bodies = create_bodies(world, robot, groups);
  create_geoms(space, robot, groups, bodies, c.body_of_geom);
  const std::vector<dJointID> joints = create_joints(world, robot, groups, bodies);
  // Servos: the controlled joints in controller order, then the held ones (target 0).
  std::vector<Servo> servos;
  const auto add_servo = [&](size_t j) {
    const JointInstance& joint = robot.joints[j];
    const bool hinge = joint.type == JointType::kRevolute;
    if (joint.locked) {  // keeps its place in controller order, drives nothing
      servos.push_back({nullptr, j, hinge, false, 0.0, 0.0});
      return;
    }
    if (hinge) {
      dJointSetHingeParam(joints[j], dParamFMax, joint.servo.max_effort);
    } else {
      dJointSetSliderParam(joints[j], dParamFMax, joint.servo.max_effort);
    }
    servos.push_back(
        {joints[j], j, hinge, hinge && joint.cyclic, joint.servo.gain, joint.servo.max_speed});
  };
  for (const TargetRange& t : robot.controlled) add_servo(static_cast<size_t>(t.joint));
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    if (robot.joints[j].held && !robot.joints[j].locked) add_servo(j);
  }
  // Continuous angles of cyclic hinges: unwrapped after every step.
  std::vector<double> last_raw(robot.joints.size(), 0.0), turned(robot.joints.size(), 0.0);
  std::vector<size_t> cyclic;
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    const JointInstance& joint = robot.joints[j];
    if (joint.cyclic && !joint.locked && joint.type == JointType::kRevolute) {
      cyclic.push_back(j);
      last_raw[j] = dJointGetHingeAngle(joints[j]);
    }
  }
  std::vector<bool> is_cyclic(robot.joints.size(), false);
  for (size_t j : cyclic) is_cyclic[j] = true;

  std::uint32_t random_state = 0;
  RandomScope random(random_state);
  std::vector<double> target(servos.size(), 0.0);
  const auto steps = [&](int n) {
    for (int k = 0; k < n; ++k) {
      for (size_t i = 0; i < servos.size(); ++i) {
        const Servo& s = servos[i];
        if (s.joint == nullptr) continue;
        double position;
        if (is_cyclic[s.index]) {
          position = turned[s.index];  // unwrapped after the last step
        } else {
          position = s.hinge ? dJointGetHingeAngle(s.joint) : dJointGetSliderPosition(s.joint);
        }
        double error = target[i] - position;
        if (s.cyclic) error = wrap(error);
        const double v = std::clamp(s.gain * error, -s.max_speed, s.max_speed);
        if (s.hinge) {
          dJointSetHingeParam(s.joint, dParamVel, v);
        } else {
          dJointSetSliderParam(s.joint, dParamVel, v);
        }
      }
      dSpaceCollide2(reinterpret_cast<dGeomID>(space), c.ground, &c, &near_ground);
      if (robot.self_collision) dSpaceCollide(space, &c, &near_self);
      if (p.direct_solver) {
        dWorldStep(world, run.settings.step);
      } else {
        dWorldQuickStep(world, run.settings.step);
      }
      dJointGroupEmpty(c.group);
      for (size_t j : cyclic) {
        const double raw = dJointGetHingeAngle(joints[j]);
        turned[j] += wrap(raw - last_raw[j]);
        last_raw[j] = raw;
      }
    }
  };
  steps(run.warmup_steps);
  for (const std::vector<double>& row : run.targets) {
    std::copy(row.begin(), row.end(), target.begin());
    steps(run.steps_per_control);
  }

  // Body 0's centre, as the plugin reports it: its group's position plus the rotated offset.
  const GroupMember& m0 = groups.members[0];
  const dReal* pos = dBodyGetPosition(bodies[static_cast<size_t>(m0.group)]);
  Vec3 x{pos[0], pos[1], pos[2]};
  if (!m0.is_frame) {
    const dReal* r = dBodyGetRotation(bodies[static_cast<size_t>(m0.group)]);
    const Vec3& o = m0.offset;
    const Vec3 d{r[0] * o[0] + r[1] * o[1] + r[2] * o[2], r[4] * o[0] + r[5] * o[1] + r[6] * o[2],
                 r[8] * o[0] + r[9] * o[1] + r[10] * o[2]};
    x = {pos[0] + d[0], pos[1] + d[1], pos[2] + d[2]};
  }
  dJointGroupDestroy(c.group);
  dSpaceDestroy(space);
  dGeomDestroy(c.ground);
  dWorldSetStepThreadingImplementation(world, nullptr, nullptr);
  dWorldDestroy(world);
  dThreadingFreeImplementation(threading);
  return x;
}

}  // namespace morphodev::ode
