#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "morphodev/io/json_schema.hpp"
#include "robot/robot_data.hpp"

namespace morphodev {
namespace {

using nlohmann::json;

std::string number_text(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

Vec3 vec3(const json& value) {
  return {value.at(0).get<double>(), value.at(1).get<double>(), value.at(2).get<double>()};
}

double norm(const Vec3& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/// Collects problems with the file name filled in.
class Reporter {
 public:
  Reporter(std::string file, std::vector<Problem>* problems)
      : file_(std::move(file)), problems_(problems) {}
  void operator()(const std::string& pointer, const std::string& message) const {
    problems_->push_back(Problem{file_, pointer, message});
  }

 private:
  std::string file_;
  std::vector<Problem>* problems_;
};

/// Bodies in file order; names unique.
std::vector<BodyInstance> parse_bodies(const json& list, const Reporter& report,
                                       std::map<std::string, int>* index) {
  std::vector<BodyInstance> bodies;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& item = list[i];
    const std::string pointer = append_pointer("/bodies", i);
    BodyInstance body;
    body.name = item.at("name").get<std::string>();
    body.size = vec3(item.at("size"));
    body.mass = item.at("mass").get<double>();
    body.pose.position = vec3(item.at("position"));
    body.collides_with_ground = item.value("collides_with_ground", true);
    if (item.contains("orientation")) {
      const json& q = item.at("orientation");
      Quaternion rotation{q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                          q[3].get<double>()};
      const double length = std::sqrt(rotation[0] * rotation[0] + rotation[1] * rotation[1] +
                                      rotation[2] * rotation[2] + rotation[3] * rotation[3]);
      if (!(length > 1e-12)) {
        report(pointer + "/orientation", "must be a non-zero quaternion (w, x, y, z)");
      } else {
        for (double& c : rotation) c /= length;
        body.pose.orientation = rotation;
      }
    }
    if (!index->emplace(body.name, static_cast<int>(i)).second) {
      report(pointer + "/name", "duplicate body name \"" + body.name + "\"");
    }
    bodies.push_back(body);
  }
  return bodies;
}

/// The servo of a joint from its own actuator or the defaults; false when there is none.
bool servo_of(const json& actuator, JointType type, const std::string& pointer,
              const Reporter& report, ServoInstance* servo) {
  servo->gain = actuator.at("gain").get<double>();
  servo->max_speed = actuator.at("max_speed").get<double>();
  const char* effort = type == JointType::kRevolute ? "max_torque" : "max_force";
  if (!actuator.contains(effort)) {
    report(pointer, std::string("missing required key \"") + effort + "\" (for a " +
                        (type == JointType::kRevolute ? "revolute" : "prismatic") + " joint)");
    return false;
  }
  servo->max_effort = actuator.at(effort).get<double>();
  return true;
}

std::vector<RobotJointSpec> parse_joints(const json& document,
                                         const std::map<std::string, int>& bodies,
                                         const Reporter& report) {
  const json& list = document.at("joints");
  std::vector<RobotJointSpec> joints;
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& item = list[i];
    const std::string pointer = append_pointer("/joints", i);
    RobotJointSpec spec;
    JointInstance& joint = spec.joint;
    joint.name = item.at("name").get<std::string>();
    if (!names.insert(joint.name).second) {
      report(pointer + "/name", "duplicate joint name \"" + joint.name + "\"");
    }
    joint.type = item.at("type").get<std::string>() == "prismatic" ? JointType::kPrismatic
                                                                   : JointType::kRevolute;
    for (const char* end : {"parent", "child"}) {
      const std::string body = item.at(end).get<std::string>();
      const auto found = bodies.find(body);
      if (found == bodies.end()) {
        report(pointer + "/" + end, "no body named \"" + body + "\"");
      } else {
        (std::string(end) == "parent" ? joint.parent : joint.child) = found->second;
      }
    }
    if (joint.parent >= 0 && joint.parent == joint.child) {
      report(pointer + "/child", "a joint cannot join a body to itself");
    }
    joint.anchor = vec3(item.at("anchor"));
    const Vec3 axis = vec3(item.at("axis"));
    const double length = norm(axis);
    if (!(length > 1e-12)) {
      report(pointer + "/axis", "must not be the zero vector");
    } else {
      joint.axis = {axis[0] / length, axis[1] / length, axis[2] / length};
    }
    spec.lower = item.at("limits").at("lower").get<double>();
    spec.upper = item.at("limits").at("upper").get<double>();
    if (spec.lower > spec.upper) {
      report(pointer + "/limits", "lower (" + number_text(spec.lower) + ") must be <= upper (" +
                                      number_text(spec.upper) + ")");
    }
    spec.target_lower = spec.lower;
    spec.target_upper = spec.upper;
    if (item.contains("target_range")) {
      spec.target_lower = item.at("target_range").at("lower").get<double>();
      spec.target_upper = item.at("target_range").at("upper").get<double>();
      if (spec.target_lower > spec.target_upper || spec.target_lower < spec.lower ||
          spec.target_upper > spec.upper) {
        report(pointer + "/target_range", "must satisfy limits.lower <= lower <= upper <= "
                                          "limits.upper");
      }
    }
    joint.locked = item.value("locked", false);
    spec.locked_position = item.value("locked_position", 0.0);
    if (joint.locked && spec.lower <= spec.upper &&
        (spec.locked_position < spec.lower || spec.locked_position > spec.upper)) {
      report(pointer + "/locked_position", "must lie within the limits [" +
                                               number_text(spec.lower) + ", " +
                                               number_text(spec.upper) + "]");
    }
    if (!joint.locked) {
      if (item.contains("actuator")) {
        servo_of(item.at("actuator"), joint.type, pointer + "/actuator", report, &joint.servo);
      } else if (document.contains("actuator_defaults")) {
        servo_of(document.at("actuator_defaults"), joint.type, pointer, report, &joint.servo);
      } else {
        report(pointer,
               "a joint that is not locked needs an \"actuator\" (or give "
               "\"actuator_defaults\")");
      }
    }
    joints.push_back(spec);
  }
  return joints;
}

/// Checks the tree; returns the root's file index (or -1) and the joint order.
int check_tree(const std::vector<BodyInstance>& bodies, const std::vector<RobotJointSpec>& joints,
               const Reporter& report, std::vector<int>* order) {
  std::vector<int> parent_joint(bodies.size(), -1);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const int child = joints[j].joint.child;
    if (child < 0) continue;
    if (parent_joint[child] >= 0) {
      report(append_pointer("/joints", j) + "/child",
             "body \"" + bodies[child].name + "\" is already the child of joint \"" +
                 joints[parent_joint[child]].joint.name + "\"; a body has at most one parent");
    } else {
      parent_joint[child] = static_cast<int>(j);
    }
  }
  std::vector<int> roots;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (parent_joint[b] < 0) roots.push_back(static_cast<int>(b));
  }
  if (roots.empty()) {
    report("/joints", "the joints form a cycle: every body is a child, there is no root body");
    return -1;
  }
  if (roots.size() > 1) {
    std::string names;
    for (const int b : roots) names += (names.empty() ? "\"" : ", \"") + bodies[b].name + "\"";
    report(append_pointer("/bodies", static_cast<std::size_t>(roots[1])),
           "expected exactly one root body (a body that is no joint's child), found " +
               std::to_string(roots.size()) + ": " + names);
    return -1;
  }
  // Breadth-first from the root: parents before children.
  std::vector<bool> reached(bodies.size(), false);
  std::vector<int> frontier{roots[0]};
  reached[roots[0]] = true;
  while (!frontier.empty()) {
    std::vector<int> next;
    for (const int body : frontier) {
      for (std::size_t j = 0; j < joints.size(); ++j) {
        const JointInstance& joint = joints[j].joint;
        if (joint.parent != body || joint.child < 0 || parent_joint[joint.child] != int(j)) {
          continue;
        }
        if (reached[joint.child]) continue;
        reached[joint.child] = true;
        order->push_back(static_cast<int>(j));
        next.push_back(joint.child);
      }
    }
    frontier = next;
  }
  bool connected = true;
  bool resolved = true;  // unknown body names are reported already; they explain the rest
  for (const RobotJointSpec& spec : joints) {
    resolved = resolved && spec.joint.parent >= 0 && spec.joint.child >= 0;
  }
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (reached[b] || parent_joint[b] < 0) continue;
    connected = false;
    if (!resolved) continue;
    report(append_pointer("/joints", static_cast<std::size_t>(parent_joint[b])),
           "joint \"" + joints[parent_joint[b]].joint.name + "\" is part of a cycle: its child \"" +
               bodies[b].name + "\" is not connected to the root body \"" + bodies[roots[0]].name +
               "\"");
  }
  return connected ? roots[0] : -1;
}

std::vector<int> parse_controlled(const json& list, const std::vector<RobotJointSpec>& joints,
                                  const std::map<std::string, int>& index, const Reporter& report) {
  std::vector<int> controlled;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string name = list[i].get<std::string>();
    const std::string pointer = append_pointer("/controlled_joints", i);
    const auto found = index.find(name);
    if (found == index.end()) {
      report(pointer, "no joint named \"" + name + "\"");
      continue;
    }
    if (joints[found->second].joint.locked) {
      report(pointer, "joint \"" + name + "\" is locked; a controlled joint must not be locked");
    }
    controlled.push_back(found->second);
  }
  return controlled;
}

MorphologyEffect parse_effect(const json& item, const std::string& pointer,
                              const MorphologyParameterSpec& spec,
                              const std::vector<RobotJointSpec>& joints,
                              const std::map<std::string, int>& index,
                              const std::vector<int>& controlled, const Reporter& report) {
  MorphologyEffect effect;
  const std::string kind = item.at("kind").get<std::string>();
  effect.kind = kind == "locked_position" ? MorphologyEffect::Kind::kLockedPosition
                : kind == "start_height"  ? MorphologyEffect::Kind::kStartHeight
                                          : MorphologyEffect::Kind::kTargetRangeScale;
  effect.factor = item.value("factor", 1.0);
  const bool needs_joints = effect.kind != MorphologyEffect::Kind::kStartHeight;
  if (needs_joints && !item.contains("joints")) {
    report(pointer, "missing required key \"joints\" (an effect of kind \"" + kind +
                        "\" names the joints it changes)");
  }
  if (!needs_joints && item.contains("joints")) {
    report(pointer + "/joints", "an effect of kind \"start_height\" takes no joints");
  }
  if (effect.kind == MorphologyEffect::Kind::kTargetRangeScale && spec.min < 0.0) {
    report(pointer,
           "a target_range_scale parameter needs min >= 0 (got " + number_text(spec.min) + ")");
  }
  if (!item.contains("joints")) return effect;
  const json& names = item.at("joints");
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string name = names[k].get<std::string>();
    const std::string where = append_pointer(pointer + "/joints", k);
    const auto found = index.find(name);
    if (found == index.end()) {
      report(where, "no joint named \"" + name + "\"");
      continue;
    }
    effect.joints.push_back(name);
    const RobotJointSpec& joint = joints[found->second];
    if (effect.kind == MorphologyEffect::Kind::kLockedPosition) {
      if (!joint.joint.locked) {
        report(where, "joint \"" + name +
                          "\" is not locked; a locked_position effect needs a "
                          "locked joint");
      } else if (spec.min < joint.lower || spec.max > joint.upper) {
        report(where, "the parameter's range [" + number_text(spec.min) + ", " +
                          number_text(spec.max) + "] must lie within joint \"" + name +
                          "\"'s limits [" + number_text(joint.lower) + ", " +
                          number_text(joint.upper) + "]");
      }
    } else if (effect.kind == MorphologyEffect::Kind::kTargetRangeScale) {
      bool is_controlled = false;
      for (const int c : controlled) is_controlled = is_controlled || c == found->second;
      if (!is_controlled) {
        report(where, "joint \"" + name +
                          "\" is not a controlled joint; only controlled joints "
                          "have a target range");
      }
    }
  }
  return effect;
}

std::vector<MorphologyParameterSpec> parse_parameters(const json& document,
                                                      const std::vector<RobotJointSpec>& joints,
                                                      const std::vector<int>& controlled,
                                                      const Reporter& report) {
  std::map<std::string, int> index;
  for (std::size_t j = 0; j < joints.size(); ++j) index.emplace(joints[j].joint.name, int(j));
  std::vector<MorphologyParameterSpec> parameters;
  if (!document.contains("morphology_parameters")) return parameters;
  const json& list = document.at("morphology_parameters");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    const json& item = list[i];
    const std::string pointer = append_pointer("/morphology_parameters", i);
    MorphologyParameterSpec spec;
    spec.name = item.at("name").get<std::string>();
    spec.default_value = item.at("default").get<double>();
    spec.min = item.at("min").get<double>();
    spec.max = item.at("max").get<double>();
    spec.unit = item.value("unit", "");
    spec.description = item.value("description", "");
    if (!names.insert(spec.name).second) {
      report(pointer + "/name", "duplicate morphology parameter name \"" + spec.name + "\"");
    }
    if (spec.min > spec.max) {
      report(pointer + "/max", "must be >= min (" + number_text(spec.min) + ")");
    } else if (spec.default_value < spec.min || spec.default_value > spec.max) {
      report(pointer + "/default", "must lie within [min, max] = [" + number_text(spec.min) + ", " +
                                       number_text(spec.max) + "]");
    }
    const json& effects = item.at("effects");
    for (std::size_t k = 0; k < effects.size(); ++k) {
      spec.effects.push_back(parse_effect(effects[k], append_pointer(pointer + "/effects", k), spec,
                                          joints, index, controlled, report));
    }
    parameters.push_back(spec);
  }
  return parameters;
}

}  // namespace

RobotModel::Data parse_robot(const json& document, const std::string& file,
                             std::vector<Problem>* problems) {
  const Reporter report(file, problems);
  RobotModel::Data data;
  data.name = document.at("name").get<std::string>();
  data.file = file;
  data.document = document;
  data.start_height = document.at("start_height").get<double>();
  if (document.value("self_collision", false)) {
    report("/self_collision", "only false is supported (contacts are robot-ground only)");
  }
  std::map<std::string, int> body_index;
  std::vector<BodyInstance> bodies = parse_bodies(document.at("bodies"), report, &body_index);
  std::vector<RobotJointSpec> joints = parse_joints(document, body_index, report);
  std::map<std::string, int> joint_index;
  for (std::size_t j = 0; j < joints.size(); ++j) joint_index.emplace(joints[j].joint.name, int(j));
  const int root = check_tree(bodies, joints, report, &data.joint_order);
  data.controlled = parse_controlled(document.at("controlled_joints"), joints, joint_index, report);
  const json& tracked = document.at("tracked_point");
  const std::string tracked_body = tracked.at("body").get<std::string>();
  const auto found = body_index.find(tracked_body);
  if (found == body_index.end()) {
    report("/tracked_point/body", "no body named \"" + tracked_body + "\"");
  } else {
    data.tracked_point.body = found->second;
  }
  if (tracked.contains("offset")) data.tracked_point.offset = vec3(tracked.at("offset"));
  data.parameters = parse_parameters(document, joints, data.controlled, report);
  if (root < 0) return data;

  // Root first, then the other bodies in file order.
  std::vector<int> new_index(bodies.size());
  data.bodies.push_back(bodies[root]);
  new_index[root] = 0;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (int(b) == root) continue;
    new_index[b] = static_cast<int>(data.bodies.size());
    data.bodies.push_back(bodies[b]);
  }
  for (RobotJointSpec& spec : joints) {
    if (spec.joint.parent >= 0) spec.joint.parent = new_index[spec.joint.parent];
    if (spec.joint.child >= 0) spec.joint.child = new_index[spec.joint.child];
  }
  data.tracked_point.body = new_index[data.tracked_point.body];
  data.joints = std::move(joints);
  return data;
}

}  // namespace morphodev
