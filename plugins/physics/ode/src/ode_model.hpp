#pragma once

/// @file
/// The ODE objects of a robot (world settings, one body per group, geoms, joints), built by the
/// same calls for the plugin's simulation and the bare reference loop, in the same order.

#include <vector>

#include <ode/ode.h>

#include "body_groups.hpp"
#include "morphodev/robot_instance.hpp"
#include "ode_parameters.hpp"

namespace morphodev::ode {

/// Sets gravity (along z), ERP, CFM, QuickStep iterations and SOR and the contact surface layer;
/// turns auto-disable off.
void configure_world(dWorldID world, const OdeParameters& parameters, double gravity);

/// One ODE body per group, in group order: the members' masses about the group frame (which sits
/// at their centre of mass), the group's pose and initial velocity, never auto-disabled.
std::vector<dBodyID> create_bodies(dWorldID world, const RobotInstance& robot,
                                   const BodyGroups& groups);

/// A geom in `space` for every body that touches the ground or (with self-collision) another
/// body, in body order, fixed to its group's ODE body at the member's offset. Geom i's data
/// pointer is i and body_of_geom[i] its robot body; self-collision pairs that can never touch
/// are filtered (filter_self_collision_pairs).
std::vector<dGeomID> create_geoms(dSpaceID space, const RobotInstance& robot,
                                  const BodyGroups& groups, const std::vector<dBodyID>& bodies,
                                  std::vector<int>& body_of_geom);

/// One ODE joint per robot joint, nullptr where the joint is merged into a group: fixed when
/// locked, else a hinge (stops only for limits inside +-pi) or a slider, with hard stops. Body 1
/// is the child, so positive positions move the child along or about +axis.
std::vector<dJointID> create_joints(dWorldID world, const RobotInstance& robot,
                                    const BodyGroups& groups, const std::vector<dBodyID>& bodies);

}  // namespace morphodev::ode
