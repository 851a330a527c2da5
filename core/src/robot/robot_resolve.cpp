#include <algorithm>
#include <cmath>

#include "morphodev/io/number_text.hpp"
#include "morphodev/robot_model.hpp"
#include "morphodev/rotation.hpp"
#include "robot/robot_data.hpp"

namespace morphodev {
namespace {

/// A rigid motion: x -> rotation * (x - pivot) + pivot + shift.
struct Motion {
  Quaternion rotation = kIdentityRotation;
  Vec3 pivot{0.0, 0.0, 0.0};
  Vec3 shift{0.0, 0.0, 0.0};

  Vec3 point(const Vec3& x) const {
    const Vec3 r = rotate(rotation, {x[0] - pivot[0], x[1] - pivot[1], x[2] - pivot[2]});
    return {r[0] + pivot[0] + shift[0], r[1] + pivot[1] + shift[1], r[2] + pivot[2] + shift[2]};
  }
  Vec3 direction(const Vec3& v) const { return rotate(rotation, v); }
};

/// The motion of a joint's child side when the joint sits at position q.
Motion joint_motion(const JointInstance& joint, double q) {
  Motion motion;
  if (joint.type == JointType::kPrismatic) {
    motion.shift = {joint.axis[0] * q, joint.axis[1] * q, joint.axis[2] * q};
  } else {
    motion.rotation = axis_angle(joint.axis, q);
    motion.pivot = joint.anchor;
  }
  return motion;
}

/// Values for every parameter, checked; out-of-range values within rounding are clamped.
MorphologyParameters checked_values(const RobotModel::Data& data,
                                    const MorphologyParameters& values) {
  MorphologyParameters full;
  for (const MorphologyParameterSpec& spec : data.parameters) full[spec.name] = spec.default_value;
  std::vector<Problem> problems;
  for (const auto& [name, value] : values) {
    const std::string& key = name;  // C++17 lambdas cannot capture structured bindings (clang)
    const auto spec = std::find_if(data.parameters.begin(), data.parameters.end(),
                                   [&](const MorphologyParameterSpec& s) { return s.name == key; });
    if (spec == data.parameters.end()) {
      std::string names;
      for (const MorphologyParameterSpec& s : data.parameters) {
        names += (names.empty() ? "" : ", ") + s.name;
      }
      problems.push_back({data.file, "/morphology_parameters",
                          "unknown morphology parameter \"" + name + "\" (robot \"" + data.name +
                              "\" has: " + (names.empty() ? "none" : names) + ")"});
      continue;
    }
    const double tolerance = 1e-9 * std::max(1.0, spec->max - spec->min);
    if (!std::isfinite(value) || value < spec->min - tolerance || value > spec->max + tolerance) {
      problems.push_back({data.file, "/morphology_parameters",
                          "morphology parameter \"" + name + "\" = " + number_text(value) +
                              " is outside its range [" + number_text(spec->min) + ", " +
                              number_text(spec->max) + "]"});
      continue;
    }
    full[name] = std::clamp(value, spec->min, spec->max);
  }
  if (!problems.empty()) throw InputError(problems);
  return full;
}

/// Bodies in the subtree below each joint (its child and everything under it).
std::vector<std::vector<int>> subtrees(const RobotModel::Data& data) {
  std::vector<std::vector<int>> below(data.joints.size());
  // Children before parents: walk the order backwards.
  for (auto it = data.joint_order.rbegin(); it != data.joint_order.rend(); ++it) {
    const JointInstance& joint = data.joints[*it].joint;
    below[*it].push_back(joint.child);
    for (std::size_t k = 0; k < data.joints.size(); ++k) {
      if (data.joints[k].joint.parent == joint.child) {
        below[*it].insert(below[*it].end(), below[k].begin(), below[k].end());
      }
    }
  }
  return below;
}

}  // namespace

RobotInstance RobotModel::resolve(const MorphologyParameters& values) const {
  const Data& data = *data_;
  const MorphologyParameters full = checked_values(data, values);

  std::vector<double> position(data.joints.size(), 0.0);
  std::vector<double> scale(data.joints.size(), 1.0);
  for (std::size_t j = 0; j < data.joints.size(); ++j) {
    const JointInstance& joint = data.joints[j].joint;
    if (joint.locked || joint.held) position[j] = data.joints[j].locked_position;
  }
  double start_height = data.start_height;
  auto joint_index = [&](const std::string& name) {
    for (std::size_t j = 0; j < data.joints.size(); ++j) {
      if (data.joints[j].joint.name == name) return j;
    }
    return data.joints.size();
  };
  for (const MorphologyParameterSpec& spec : data.parameters) {
    const double value = full.at(spec.name);
    for (const MorphologyEffect& effect : spec.effects) {
      switch (effect.kind) {
        case MorphologyEffect::Kind::kStartHeight:
          start_height += effect.factor * value;
          break;
        case MorphologyEffect::Kind::kLockedPosition:
          for (const std::string& name : effect.joints) position[joint_index(name)] = value;
          break;
        case MorphologyEffect::Kind::kTargetRangeScale:
          for (const std::string& name : effect.joints) scale[joint_index(name)] *= value;
          break;
      }
    }
  }

  RobotInstance robot;
  robot.name = data.name;
  robot.bodies = data.bodies;
  for (const RobotJointSpec& spec : data.joints) robot.joints.push_back(spec.joint);
  // Deepest joints first, each moving its subtree (and the joints inside it) in the
  // reference frame; ancestors then move the already posed subtree.
  const std::vector<std::vector<int>> below = subtrees(data);
  for (auto it = data.joint_order.rbegin(); it != data.joint_order.rend(); ++it) {
    const int j = *it;
    if (position[j] == 0.0) continue;
    const Motion motion = joint_motion(robot.joints[j], position[j]);
    for (const int body : below[j]) {
      Pose& pose = robot.bodies[body].pose;
      pose.position = motion.point(pose.position);
      pose.orientation = multiply(motion.rotation, pose.orientation);
      for (JointInstance& inner : robot.joints) {
        if (inner.parent != body) continue;
        inner.anchor = motion.point(inner.anchor);
        inner.axis = motion.direction(inner.axis);
      }
    }
  }
  for (BodyInstance& body : robot.bodies) body.pose.position[2] += start_height;
  for (std::size_t j = 0; j < robot.joints.size(); ++j) {
    JointInstance& joint = robot.joints[j];
    joint.anchor[2] += start_height;
    joint.lower = data.joints[j].lower - position[j];
    joint.upper = data.joints[j].upper - position[j];
  }
  for (const int j : data.controlled) {
    const RobotJointSpec& spec = data.joints[j];
    const double lower = std::clamp(spec.target_lower * scale[j], spec.lower, spec.upper);
    const double upper = std::clamp(spec.target_upper * scale[j], spec.lower, spec.upper);
    robot.controlled.push_back(TargetRange{j, lower - position[j], upper - position[j]});
  }
  robot.tracked_point = data.tracked_point;
  robot.self_collision = data.self_collision;
  robot.collision_exclusions = data.collision_exclusions;
  return robot;
}

}  // namespace morphodev
