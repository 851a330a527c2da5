#include "body_groups.hpp"

#include <cmath>
#include <numeric>

namespace morphodev::ode {

namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[static_cast<size_t>(i)] != i) {
    parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
    i = parent[static_cast<size_t>(i)];
  }
  return i;
}

}  // namespace

BodyGroups group_bodies(const RobotInstance& robot, bool merge) {
  const size_t n = robot.bodies.size();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  BodyGroups result;
  result.merged_joint.assign(robot.joints.size(), false);
  if (merge) {
    for (size_t j = 0; j < robot.joints.size(); ++j) {
      const JointInstance& joint = robot.joints[j];
      if (!joint.locked) continue;
      const int a = find_root(parent, joint.parent);
      const int b = find_root(parent, joint.child);
      if (a != b) parent[static_cast<size_t>(std::max(a, b))] = std::min(a, b);
      result.merged_joint[j] = true;
    }
  }
  // Number the groups in order of their smallest body.
  std::vector<int> group_of_root(n, -1);
  result.members.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const int root = find_root(parent, static_cast<int>(i));
    int& g = group_of_root[static_cast<size_t>(root)];
    if (g < 0) {
      g = static_cast<int>(result.groups.size());
      result.groups.emplace_back();
    }
    result.groups[static_cast<size_t>(g)].bodies.push_back(static_cast<int>(i));
    result.members[i].group = g;
  }
  for (BodyGroup& group : result.groups) {
    Vec3 com{0.0, 0.0, 0.0};
    Vec3 momentum{0.0, 0.0, 0.0};
    for (int b : group.bodies) {
      const BodyInstance& body = robot.bodies[static_cast<size_t>(b)];
      group.mass += body.mass;
      for (int k = 0; k < 3; ++k) {
        com[static_cast<size_t>(k)] += body.mass * body.pose.position[static_cast<size_t>(k)];
        momentum[static_cast<size_t>(k)] +=
            body.mass * body.initial_velocity[static_cast<size_t>(k)];
      }
    }
    const BodyInstance& first = robot.bodies[static_cast<size_t>(group.bodies.front())];
    if (group.bodies.size() == 1) {
      group.pose = first.pose;
      group.initial_velocity = first.initial_velocity;
      continue;
    }
    for (size_t k = 0; k < 3; ++k) {
      com[k] /= group.mass;
      group.initial_velocity[k] = momentum[k] / group.mass;
    }
    group.pose.position = com;
    group.pose.orientation = first.pose.orientation;
    const Quaternion inverse = conjugate(first.pose.orientation);
    for (int b : group.bodies) {
      const BodyInstance& body = robot.bodies[static_cast<size_t>(b)];
      GroupMember& member = result.members[static_cast<size_t>(b)];
      const Vec3 d{body.pose.position[0] - com[0], body.pose.position[1] - com[1],
                   body.pose.position[2] - com[2]};
      member.offset = rotate(inverse, d);
      member.rotation = multiply(inverse, body.pose.orientation);
      member.is_frame = false;
    }
  }
  return result;
}

}  // namespace morphodev::ode
