#pragma once

/// @file
/// What the conformance tests share: the plugin under test, loaded through the registry, and
/// small simulation helpers.

#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphodev/physics.hpp"
#include "morphodev/robot_instance.hpp"

namespace morphodev::conformance {

/// Sets the dotted name of the physics plugin under test (from the command line).
void set_plugin_name(const std::string& name);

/// Sets the quadruped robot file the suite loads (default experiments/robots/quadruped_8dof.json).
void set_robot_file(const std::string& file);

/// The dotted name of the physics plugin under test.
const std::string& plugin_name();

/// The plugin under test, created through the registry from the build's plugin folder with
/// `params` (plugin-specific keys only where every backend shares them, e.g. "friction").
std::shared_ptr<PhysicsBackend> backend(const nlohmann::json& params = nlohmann::json::object());

/// A simulation of `robot` (default settings: 5 ms step, gravity -9.81 m/s^2).
std::unique_ptr<Simulation> simulate(const RobotInstance& robot,
                                     const nlohmann::json& params = nlohmann::json::object(),
                                     const PhysicsSettings& settings = PhysicsSettings{});

/// Steps `count` times and returns the observation after the last step.
const Observation& run_steps(Simulation& simulation, int count);

/// The quadruped standing with `extension` and `range_scale`: the real robot file
/// (experiments/robots/quadruped_8dof.json) when the robot model is available, else the
/// hand-built fixture with the same geometry.
RobotInstance quadruped_robot(double extension, double range_scale = 1.0);

/// The sag the plugin under test predicts for a servo-held prismatic joint carrying `load` N:
/// physics.ode's motor is a velocity constraint softened by the world CFM (speed error CFM F),
/// so gain x = CFM F; physics.simbody's servo force is k_v (gain x), so x = F / (k_v gain).
double predicted_held_sag(double load, const ServoInstance& servo);

/// Which quadruped quadruped_robot() returns ("robot file" or "fixture").
std::string quadruped_source();

}  // namespace morphodev::conformance
