#pragma once

/// @file
/// Self-collision pairs that can never make contacts, dropped by ODE before any test.

#include <vector>

#include <ode/ode.h>

#include "morphodev/robot_instance.hpp"

namespace morphodev::ode {

/// Gives geom i (of robot body body_of_geom[i]) category bit i and collide bits for exactly the
/// geoms it may touch: another ODE body, and bodies_collide() true. ODE's spaces test these bits
/// before a pair's bounding boxes (collideAABBs), so excluded pairs cost nothing, while the
/// remaining pairs reach the near callback in the same order as without the bits: the contacts
/// and their order are unchanged. Does nothing without self-collision or with more than 64
/// geoms (the callbacks still filter every pair). The ground keeps ODE's default bits (all
/// set), so every geom still meets it.
void filter_self_collision_pairs(const RobotInstance& robot, const std::vector<dGeomID>& geoms,
                                 const std::vector<int>& body_of_geom);

}  // namespace morphodev::ode
