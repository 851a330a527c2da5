// The bare ODE reference loop of `morphodev bench physics`: the same robot, the same servo law,
// the same contacts and the same step count as the physics.ode plugin, written as straight ODE
// calls in one function, so that its speed is the limit for the engine.
//
// morphodev_bench_ode_bare ROBOT_FILE MORPHOLOGY_JSON PARAMS_JSON TARGETS_FILE
//                          STEPS_PER_CONTROL EVALUATIONS THREADS
//
// TARGETS_FILE holds one line of joint targets per control step (the controller's outputs,
// recorded by the bench). Prints one JSON object.
#include <ode/ode.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "body_groups.hpp"
#include "morphodev/robot_model.hpp"

namespace {

thread_local std::uint32_t t_random = 0;

}  // namespace

// Per-thread QuickStep randomness, as in the plugin (no shared seed between threads).
extern "C" unsigned long dRand(void) {
  t_random = 1664525u * t_random + 1013904223u;
  return t_random;
}

namespace {

struct Settings {
  int iterations = 20;
  double sor = 1.3, erp = 0.2, cfm = 1e-5, friction = 1.0;
  int max_contacts = 4;
  double contact_erp = 0.2, contact_cfm = 1e-3, surface_layer = 0.0001;
  bool merge = true;
  bool direct = false;
  double step = 0.005;
};

struct World {
  dWorldID world;
  dJointGroupID contacts;
  dGeomID ground;
  dSurfaceParameters surface;
  int max_contacts;
  dContact buffer[64];
};

void near_ground(void* data, dGeomID a, dGeomID b) {
  World& w = *static_cast<World*>(data);
  const int n = dCollide(a, b, w.max_contacts, &w.buffer[0].geom, sizeof(dContact));
  for (int i = 0; i < n; ++i) {
    w.buffer[i].surface = w.surface;
    dJointID c = dJointCreateContact(w.world, w.contacts, &w.buffer[i]);
    dJointAttach(c, dGeomGetBody(w.buffer[i].geom.g1), dGeomGetBody(w.buffer[i].geom.g2));
  }
}

// One evaluation; returns the final x of body 0.
double evaluate(const morphodev::RobotInstance& robot, const morphodev::ode::BodyGroups& groups,
                const Settings& s, const std::vector<std::vector<double>>& targets,
                int steps_per_control) {
  t_random = 0;
  World w;
  w.world = dWorldCreate();
  dThreadingImplementationID threading = dThreadingAllocateSelfThreadedImplementation();
  dWorldSetStepThreadingImplementation(w.world, dThreadingImplementationGetFunctions(threading),
                                       threading);
  dWorldSetGravity(w.world, 0, 0, -9.81);
  dWorldSetERP(w.world, s.erp);
  dWorldSetCFM(w.world, s.cfm);
  dWorldSetQuickStepNumIterations(w.world, s.iterations);
  dWorldSetQuickStepW(w.world, s.sor);
  dWorldSetContactSurfaceLayer(w.world, s.surface_layer);
  dSpaceID space = dSimpleSpaceCreate(nullptr);
  w.ground = dCreatePlane(nullptr, 0, 0, 1, 0);
  w.contacts = dJointGroupCreate(0);
  w.surface = dSurfaceParameters{};
  w.surface.mode = dContactApprox1 | dContactSoftERP | dContactSoftCFM;
  w.surface.mu = s.friction;
  w.surface.soft_erp = s.contact_erp;
  w.surface.soft_cfm = s.contact_cfm;
  w.max_contacts = s.max_contacts;

  std::vector<dBodyID> bodies;
  for (const auto& g : groups.groups) {
    dMass total;
    dMassSetZero(&total);
    for (int b : g.bodies) {
      const auto& body = robot.bodies[static_cast<size_t>(b)];
      const auto& m = groups.members[static_cast<size_t>(b)];
      dMass mb;
      dMassSetBoxTotal(&mb, body.mass, body.size[0], body.size[1], body.size[2]);
      if (!m.is_frame) {
        dMatrix3 r;
        const dQuaternion q{m.rotation[0], m.rotation[1], m.rotation[2], m.rotation[3]};
        dRfromQ(r, q);
        dMassRotate(&mb, r);
        dMassTranslate(&mb, m.offset[0], m.offset[1], m.offset[2]);
      }
      dMassAdd(&total, &mb);
    }
    dMassTranslate(&total, -total.c[0], -total.c[1], -total.c[2]);
    total.c[0] = total.c[1] = total.c[2] = 0.0;
    dBodyID body = dBodyCreate(w.world);
    dBodySetMass(body, &total);
    dBodySetPosition(body, g.pose.position[0], g.pose.position[1], g.pose.position[2]);
    const dQuaternion q{g.pose.orientation[0], g.pose.orientation[1], g.pose.orientation[2],
                        g.pose.orientation[3]};
    dBodySetQuaternion(body, q);
    dBodySetAutoDisableFlag(body, 0);
    bodies.push_back(body);
  }
  for (size_t b = 0; b < robot.bodies.size(); ++b) {
    const auto& body = robot.bodies[b];
    if (!body.collides_with_ground) continue;
    const auto& m = groups.members[b];
    dGeomID box = dCreateBox(space, body.size[0], body.size[1], body.size[2]);
    dGeomSetBody(box, bodies[static_cast<size_t>(m.group)]);
    if (!m.is_frame) {
      dGeomSetOffsetPosition(box, m.offset[0], m.offset[1], m.offset[2]);
      const dQuaternion q{m.rotation[0], m.rotation[1], m.rotation[2], m.rotation[3]};
      dGeomSetOffsetQuaternion(box, q);
    }
  }
  std::vector<dJointID> joints(robot.joints.size(), nullptr);
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    if (groups.merged_joint[j]) continue;
    const auto& joint = robot.joints[j];
    dBodyID parent =
        bodies[static_cast<size_t>(groups.members[static_cast<size_t>(joint.parent)].group)];
    dBodyID child =
        bodies[static_cast<size_t>(groups.members[static_cast<size_t>(joint.child)].group)];
    dJointID id;
    if (joint.locked) {
      id = dJointCreateFixed(w.world, nullptr);
      dJointAttach(id, child, parent);
      dJointSetFixed(id);
    } else {
      id = dJointCreateHinge(w.world, nullptr);
      dJointAttach(id, child, parent);
      dJointSetHingeAnchor(id, joint.anchor[0], joint.anchor[1], joint.anchor[2]);
      dJointSetHingeAxis(id, joint.axis[0], joint.axis[1], joint.axis[2]);
      dJointSetHingeParam(id, dParamLoStop, joint.lower);
      dJointSetHingeParam(id, dParamHiStop, joint.upper);
      dJointSetHingeParam(id, dParamStopCFM, 0.0);
    }
    joints[j] = id;
  }
  struct Servo {
    dJointID joint;
    double gain, max_speed;
  };
  std::vector<Servo> servos;
  for (const auto& c : robot.controlled) {
    const auto& joint = robot.joints[static_cast<size_t>(c.joint)];
    dJointSetHingeParam(joints[static_cast<size_t>(c.joint)], dParamFMax, joint.servo.max_effort);
    servos.push_back(
        {joints[static_cast<size_t>(c.joint)], joint.servo.gain, joint.servo.max_speed});
  }

  for (const auto& step_targets : targets) {
    for (int k = 0; k < steps_per_control; ++k) {
      for (size_t i = 0; i < servos.size(); ++i) {
        const double v =
            std::clamp(servos[i].gain * (step_targets[i] - dJointGetHingeAngle(servos[i].joint)),
                       -servos[i].max_speed, servos[i].max_speed);
        dJointSetHingeParam(servos[i].joint, dParamVel, v);
      }
      dSpaceCollide2(reinterpret_cast<dGeomID>(space), w.ground, &w, &near_ground);
      if (s.direct) {
        dWorldStep(w.world, s.step);
      } else {
        dWorldQuickStep(w.world, s.step);
      }
      dJointGroupEmpty(w.contacts);
    }
  }
  const double x = dBodyGetPosition(bodies[0])[0];
  dJointGroupDestroy(w.contacts);
  dSpaceDestroy(space);
  dGeomDestroy(w.ground);
  dWorldSetStepThreadingImplementation(w.world, nullptr, nullptr);
  dWorldDestroy(w.world);
  dThreadingFreeImplementation(threading);
  return x;
}

void prepare_thread() {
  thread_local bool ready = false;
  if (!ready) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    ready = true;
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 8) {
    std::cerr << "usage: morphodev_bench_ode_bare ROBOT_FILE MORPHOLOGY_JSON PARAMS_JSON "
                 "TARGETS_FILE STEPS_PER_CONTROL EVALUATIONS THREADS\n";
    return 2;
  }
  try {
    const auto morphology = nlohmann::json::parse(argv[2]).get<std::map<std::string, double>>();
    const auto robot = morphodev::RobotModel::load(argv[1]).resolve(morphology);
    const nlohmann::json p = nlohmann::json::parse(argv[3]);
    Settings s;
    s.iterations = p.value("solver_iterations", s.iterations);
    s.sor = p.value("sor", s.sor);
    s.erp = p.value("erp", s.erp);
    s.cfm = p.value("cfm", s.cfm);
    s.friction = p.value("friction", s.friction);
    s.max_contacts = std::min(64, p.value("max_contacts", s.max_contacts));
    s.contact_erp = p.value("contact_erp", s.contact_erp);
    s.contact_cfm = p.value("contact_cfm", s.contact_cfm);
    s.surface_layer = p.value("contact_surface_layer", s.surface_layer);
    s.merge = p.value("merge_locked_joints", s.merge);
    s.step = p.value("step", s.step);
    s.direct = p.value("solver", std::string("quickstep")) == "direct";
    std::vector<std::vector<double>> targets;
    std::ifstream in(argv[4]);
    for (std::string line; std::getline(in, line);) {
      std::istringstream fields(line);
      std::vector<double> row;
      for (double v; fields >> v;) row.push_back(v);
      if (row.size() == robot.controlled.size()) targets.push_back(row);
    }
    const int steps_per_control = std::stoi(argv[5]);
    const int evaluations = std::stoi(argv[6]);
    const int threads = std::stoi(argv[7]);
    if (targets.empty() || steps_per_control < 1 || evaluations < 1 || threads < 1) {
      std::cerr << "morphodev_bench_ode_bare: nothing to run\n";
      return 2;
    }
    for (const auto& j : robot.joints) {
      if (!j.locked && j.type != morphodev::JointType::kRevolute) {
        std::cerr << "morphodev_bench_ode_bare: only revolute controlled joints\n";
        return 2;
      }
    }
    dInitODE2(0);
    prepare_thread();
    const auto groups = morphodev::ode::group_bodies(robot, s.merge);
    evaluate(robot, groups, s, targets, steps_per_control);  // warm-up
    using clock = std::chrono::steady_clock;
    const std::clock_t cpu0 = std::clock();
    const auto t0 = clock::now();
    double final_x = 0.0;
    for (int e = 0; e < evaluations; ++e)
      final_x = evaluate(robot, groups, s, targets, steps_per_control);
    const double one = std::chrono::duration<double>(clock::now() - t0).count();
    const double cpu_ms =
        1000.0 * static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC / evaluations;
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism,
                              static_cast<size_t>(threads));
    tbb::task_arena arena(threads);
    const std::clock_t cpu1 = std::clock();
    const auto t1 = clock::now();
    arena.execute([&] {
      tbb::parallel_for(0, evaluations, [&](int) {
        prepare_thread();
        evaluate(robot, groups, s, targets, steps_per_control);
      });
    });
    const double all = std::chrono::duration<double>(clock::now() - t1).count();
    const double parallel_cpu_ms =
        1000.0 * static_cast<double>(std::clock() - cpu1) / CLOCKS_PER_SEC / evaluations;
    nlohmann::json out{{"evaluations", evaluations},
                       {"threads", threads},
                       {"one_thread_evaluations_per_second", evaluations / one},
                       {"all_threads_evaluations_per_second", evaluations / all},
                       {"cpu_ms_per_evaluation", cpu_ms},
                       {"parallel_cpu_ms_per_evaluation", parallel_cpu_ms},
                       {"final_x", final_x}};
    std::cout << out.dump() << '\n';
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "morphodev_bench_ode_bare: " << e.what() << '\n';
    return 2;
  }
}
