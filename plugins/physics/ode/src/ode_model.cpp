#include "ode_model.hpp"

#include <cmath>
#include <cstdint>

#include "collision_filter.hpp"

namespace morphodev::ode {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

void configure_world(dWorldID world, const OdeParameters& parameters, double gravity) {
  dWorldSetGravity(world, 0.0, 0.0, gravity);
  dWorldSetERP(world, parameters.erp);
  dWorldSetCFM(world, parameters.cfm);
  dWorldSetQuickStepNumIterations(world, parameters.solver_iterations);
  dWorldSetQuickStepW(world, parameters.sor);
  dWorldSetContactSurfaceLayer(world, parameters.contact_surface_layer);
  dWorldSetAutoDisableFlag(world, 0);
}

std::vector<dBodyID> create_bodies(dWorldID world, const RobotInstance& robot,
                                   const BodyGroups& groups) {
  std::vector<dBodyID> bodies;
  for (const BodyGroup& group : groups.groups) {
    dMass total;
    dMassSetZero(&total);
    for (int b : group.bodies) {
      const BodyInstance& body = robot.bodies[static_cast<size_t>(b)];
      const GroupMember& member = groups.members[static_cast<size_t>(b)];
      dMass m;
      const InertiaTensor i = body_inertia(body);
      dMassSetParameters(&m, body.mass, 0.0, 0.0, 0.0, i[0], i[1], i[2], i[3], i[4], i[5]);
      if (!member.is_frame) {
        dMatrix3 r;
        const dQuaternion q{member.rotation[0], member.rotation[1], member.rotation[2],
                            member.rotation[3]};
        dRfromQ(r, q);
        dMassRotate(&m, r);
        dMassTranslate(&m, member.offset[0], member.offset[1], member.offset[2]);
      }
      dMassAdd(&total, &m);
    }
    // The frame sits at the centre of mass up to rounding; make it exact for ODE.
    dMassTranslate(&total, -total.c[0], -total.c[1], -total.c[2]);
    total.c[0] = total.c[1] = total.c[2] = 0.0;
    dBodyID body = dBodyCreate(world);
    dBodySetMass(body, &total);
    dBodySetPosition(body, group.pose.position[0], group.pose.position[1], group.pose.position[2]);
    const dQuaternion q{group.pose.orientation[0], group.pose.orientation[1],
                        group.pose.orientation[2], group.pose.orientation[3]};
    dBodySetQuaternion(body, q);
    dBodySetLinearVel(body, group.initial_velocity[0], group.initial_velocity[1],
                      group.initial_velocity[2]);
    dBodySetAutoDisableFlag(body, 0);
    bodies.push_back(body);
  }
  return bodies;
}

std::vector<dGeomID> create_geoms(dSpaceID space, const RobotInstance& robot,
                                  const BodyGroups& groups, const std::vector<dBodyID>& bodies,
                                  std::vector<int>& body_of_geom) {
  std::vector<dGeomID> geoms;
  body_of_geom.clear();
  for (size_t b = 0; b < robot.bodies.size(); ++b) {
    const BodyInstance& body = robot.bodies[b];
    if (!body.collides_with_ground && !robot.self_collision) continue;
    const GroupMember& member = groups.members[b];
    dGeomID geom = body.shape == BodyShape::kCylinder
                       ? dCreateCylinder(space, body.size[0] / 2.0, body.size[2])
                       : dCreateBox(space, body.size[0], body.size[1], body.size[2]);
    dGeomSetBody(geom, bodies[static_cast<size_t>(member.group)]);
    if (!member.is_frame) {
      dGeomSetOffsetPosition(geom, member.offset[0], member.offset[1], member.offset[2]);
      const dQuaternion q{member.rotation[0], member.rotation[1], member.rotation[2],
                          member.rotation[3]};
      dGeomSetOffsetQuaternion(geom, q);
    }
    dGeomSetData(geom, reinterpret_cast<void*>(static_cast<std::uintptr_t>(geoms.size())));
    geoms.push_back(geom);
    body_of_geom.push_back(static_cast<int>(b));
  }
  filter_self_collision_pairs(robot, geoms, body_of_geom);
  return geoms;
}

std::vector<dJointID> create_joints(dWorldID world, const RobotInstance& robot,
                                    const BodyGroups& groups, const std::vector<dBodyID>& bodies) {
  std::vector<dJointID> joints(robot.joints.size(), nullptr);
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    if (groups.merged_joint[j]) continue;
    const JointInstance& joint = robot.joints[j];
    dBodyID parent =
        bodies[static_cast<size_t>(groups.members[static_cast<size_t>(joint.parent)].group)];
    dBodyID child =
        bodies[static_cast<size_t>(groups.members[static_cast<size_t>(joint.child)].group)];
    dJointID id = nullptr;
    if (joint.locked) {
      id = dJointCreateFixed(world, nullptr);
      dJointAttach(id, child, parent);
      dJointSetFixed(id);
    } else if (joint.type == JointType::kRevolute) {
      id = dJointCreateHinge(world, nullptr);
      dJointAttach(id, child, parent);
      dJointSetHingeAnchor(id, joint.anchor[0], joint.anchor[1], joint.anchor[2]);
      dJointSetHingeAxis(id, joint.axis[0], joint.axis[1], joint.axis[2]);
      if (joint.lower > -kPi) dJointSetHingeParam(id, dParamLoStop, joint.lower);
      if (joint.upper < kPi) dJointSetHingeParam(id, dParamHiStop, joint.upper);
      dJointSetHingeParam(id, dParamStopCFM, 0.0);  // hard stops, even against the motor
    } else {
      id = dJointCreateSlider(world, nullptr);
      dJointAttach(id, child, parent);
      dJointSetSliderAxis(id, joint.axis[0], joint.axis[1], joint.axis[2]);
      if (std::isfinite(joint.lower)) dJointSetSliderParam(id, dParamLoStop, joint.lower);
      if (std::isfinite(joint.upper)) dJointSetSliderParam(id, dParamHiStop, joint.upper);
      dJointSetSliderParam(id, dParamStopCFM, 0.0);
    }
    joints[j] = id;
  }
  return joints;
}

}  // namespace morphodev::ode
