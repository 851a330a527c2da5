#pragma once

/// @file
/// The bare ODE reference loop: one evaluation of a robot written as straight ODE calls in one
/// function (no Simulation object, no virtual calls, no observations, no sanity checks), with
/// the same bodies, joints, servos, contacts, parameters and step count as the physics.ode
/// plugin; the world, bodies, geoms and joints are built by the plugin's own ode_model.hpp. Its
/// speed is the limit for the engine, and it reproduces the plugin's trajectory bit for bit
/// (`morphodev bench physics` checks both).

#include <vector>

#include "morphodev/geometry.hpp"
#include "morphodev/reference_loop.hpp"
#include "morphodev/robot_instance.hpp"
#include "ode_parameters.hpp"

namespace morphodev::ode {

/// Runs one evaluation and returns the final world position of body 0 (computed as the
/// plugin's observation computes it). The robot must have unit quaternions and axes.
/// Call prepare_thread() on the calling thread first.
Vec3 bare_evaluation(const RobotInstance& robot, const OdeParameters& parameters,
                     const ReferenceRun& run);

}  // namespace morphodev::ode
