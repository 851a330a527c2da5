#include <array>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include "morphodev/io/json_schema.hpp"
#include "morphodev/io/number_text.hpp"
#include "robot/robot_data.hpp"

namespace morphodev {
namespace {

using nlohmann::json;

Vec3 vec3(const json& value) {
  return {value.at(0).get<double>(), value.at(1).get<double>(), value.at(2).get<double>()};
}

double norm(const Vec3& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

/// Rotation matrix of a unit quaternion (w, x, y, z), row-major.
std::array<std::array<double, 3>, 3> rotation_matrix(const Quaternion& q) {
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

/// Whether the symmetric matrix {a, b, c, ab, ac, bc} is positive definite (Sylvester).
bool definite(const InertiaTensor& m) {
  const double a = m[0], b = m[1], c = m[2], ab = m[3], ac = m[4], bc = m[5];
  const double det = a * (b * c - bc * bc) - ab * (ab * c - bc * ac) + ac * (ab * bc - b * ac);
  return a > 0 && a * b - ab * ab > 0 && det > 0;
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

/// A unit quaternion from a JSON array of 4 numbers; false for the zero quaternion.
bool unit_quaternion(const json& q, Quaternion* out) {
  Quaternion rotation{q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                      q[3].get<double>()};
  const double length = std::sqrt(rotation[0] * rotation[0] + rotation[1] * rotation[1] +
                                  rotation[2] * rotation[2] + rotation[3] * rotation[3]);
  if (!(length > 1e-12)) return false;
  for (double& c : rotation) c /= length;
  *out = rotation;
  return true;
}

/// The body's own inertia tensor (body frame) from its "inertia" object; reports problems.
std::optional<InertiaTensor> parse_inertia(const json& item, const std::string& pointer,
                                           const Reporter& report) {
  const bool moments = item.contains("moments");
  const bool tensor = item.contains("tensor");
  if (moments == tensor) {
    report(pointer,
           "give exactly one of \"moments\" (principal moments, with an optional "
           "\"frame\") or \"tensor\"");
    return std::nullopt;
  }
  if (tensor && item.contains("frame")) {
    report(pointer + "/frame", "a frame goes with \"moments\"; a \"tensor\" is in the body frame");
    return std::nullopt;
  }
  InertiaTensor inertia{};
  if (moments) {
    const Vec3 m = vec3(item.at("moments"));
    Quaternion frame = kIdentityRotation;
    if (item.contains("frame") && !unit_quaternion(item.at("frame"), &frame)) {
      report(pointer + "/frame", "must be a non-zero quaternion (w, x, y, z)");
      return std::nullopt;
    }
    // R diag(m) R^T in the body frame.
    const auto r = rotation_matrix(frame);
    auto entry = [&](int i, int k) {
      return r[i][0] * m[0] * r[k][0] + r[i][1] * m[1] * r[k][1] + r[i][2] * m[2] * r[k][2];
    };
    inertia = {entry(0, 0), entry(1, 1), entry(2, 2), entry(0, 1), entry(0, 2), entry(1, 2)};
  } else {
    const json& t = item.at("tensor");
    for (std::size_t i = 0; i < 6; ++i) inertia[i] = t[i].get<double>();
  }
  // Positive definite only: the study's scene sets moments that break the triangle inequality
  // (I1 + I2 >= I3) of any real body, and ODE (which it ran on) accepts them.
  if (!definite(inertia)) {
    report(pointer + (moments ? "/moments" : "/tensor"), "must be positive definite");
    return std::nullopt;
  }
  return inertia;
}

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
    if (item.value("shape", "box") == "cylinder") {
      body.shape = BodyShape::kCylinder;
      if (std::abs(body.size[0] - body.size[1]) > 1e-12 * std::max(body.size[0], body.size[1])) {
        report(pointer + "/size",
               "a cylinder's first two extents are its diameter and must be "
               "equal (got " +
                   number_text(body.size[0]) + " and " + number_text(body.size[1]) + ")");
      }
    }
    if (item.contains("orientation") &&
        !unit_quaternion(item.at("orientation"), &body.pose.orientation)) {
      report(pointer + "/orientation", "must be a non-zero quaternion (w, x, y, z)");
    }
    if (item.contains("inertia")) {
      body.inertia = parse_inertia(item.at("inertia"), pointer + "/inertia", report);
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
    if (item.contains("limits")) {
      spec.lower = item.at("limits").at("lower").get<double>();
      spec.upper = item.at("limits").at("upper").get<double>();
    } else if (joint.type == JointType::kRevolute) {
      joint.cyclic = true;
      spec.lower = -HUGE_VAL;
      spec.upper = HUGE_VAL;
    } else {
      report(pointer,
             "missing required key \"limits\" (only a revolute joint may go without "
             "limits: it is then cyclic)");
    }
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
        report(pointer + "/target_range",
               "must satisfy limits.lower <= lower <= upper <= "
               "limits.upper");
      }
    }
    joint.locked = item.value("locked", false);
    joint.held = item.value("held", false);
    if (joint.locked && joint.held) {
      report(pointer + "/held",
             "a joint is either locked (rigid) or held (by its actuator), "
             "not both");
    }
    spec.locked_position = item.value("locked_position", 0.0);
    if ((joint.locked || joint.held) && spec.lower <= spec.upper &&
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
    for (std::size_t k = 0; k < roots.size() && k < 10; ++k) {
      names += (names.empty() ? "\"" : ", \"") + bodies[roots[k]].name + "\"";
    }
    if (roots.size() > 10) names += ", ...";
    report(append_pointer("/bodies", static_cast<std::size_t>(roots[1])),
           "expected exactly one root body (a body that is no joint's child), found " +
               std::to_string(roots.size()) + ": " + names);
    return -1;
  }
  // Breadth-first from the root: parents before children, each body's joints in file order
  // (an adjacency list keeps it linear in the robot's size).
  std::vector<std::vector<int>> child_joints(bodies.size());
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const JointInstance& joint = joints[j].joint;
    if (joint.parent < 0 || joint.child < 0 || parent_joint[joint.child] != int(j)) continue;
    child_joints[joint.parent].push_back(static_cast<int>(j));
  }
  std::vector<bool> reached(bodies.size(), false);
  std::vector<int> frontier{roots[0]};
  reached[roots[0]] = true;
  while (!frontier.empty()) {
    std::vector<int> next;
    for (const int body : frontier) {
      for (const int j : child_joints[body]) {
        const JointInstance& joint = joints[j].joint;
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
    } else if (joints[found->second].joint.held) {
      report(pointer, "joint \"" + name +
                          "\" is held at a set position; a controlled joint "
                          "must not be held");
    } else if (!std::isfinite(joints[found->second].target_lower) ||
               !std::isfinite(joints[found->second].target_upper)) {
      report(pointer, "joint \"" + name +
                          "\" is cyclic (no limits); a controlled cyclic joint "
                          "needs a \"target_range\"");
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
      if (!joint.joint.locked && !joint.joint.held) {
        report(where, "joint \"" + name +
                          "\" is neither locked nor held; a locked_position effect needs a "
                          "locked or held joint");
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

/// Body pairs (first < second, new indices) that never collide: those joined by a joint, then
/// the file's self_collision_exclude pairs; sorted, no duplicates.
std::vector<std::pair<int, int>> collision_exclusions(const json& document,
                                                      const std::map<std::string, int>& bodies,
                                                      const std::vector<int>& new_index,
                                                      const std::vector<RobotJointSpec>& joints,
                                                      const Reporter& report) {
  std::set<std::pair<int, int>> pairs;
  auto add = [&](int a, int b) {
    if (a >= 0 && b >= 0) pairs.insert({std::min(a, b), std::max(a, b)});
  };
  for (const RobotJointSpec& spec : joints) add(spec.joint.parent, spec.joint.child);
  if (document.contains("self_collision_exclude")) {
    const json& list = document.at("self_collision_exclude");
    for (std::size_t i = 0; i < list.size(); ++i) {
      int ends[2] = {-1, -1};
      for (std::size_t k = 0; k < 2; ++k) {
        const std::string name = list[i][k].get<std::string>();
        const auto found = bodies.find(name);
        if (found == bodies.end()) {
          report(append_pointer(append_pointer("/self_collision_exclude", i), k),
                 "no body named \"" + name + "\"");
        } else {
          ends[k] = new_index[found->second];
        }
      }
      if (ends[0] >= 0 && ends[0] == ends[1]) {
        report(append_pointer("/self_collision_exclude", i),
               "names the same body twice; a pair needs two bodies");
      } else if (ends[0] >= 0 && ends[1] >= 0) {
        add(ends[0], ends[1]);
      }
    }
  }
  return {pairs.begin(), pairs.end()};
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
  data.self_collision = document.value("self_collision", false);
  data.collision_exclusions =
      collision_exclusions(document, body_index, new_index, data.joints, report);
  return data;
}

}  // namespace morphodev
