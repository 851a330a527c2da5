#include "mujoco_model.hpp"

#include <cmath>
#include <cstring>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Geometry>

namespace morphodev::mujoco {

namespace {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void refuse(const std::string& what) {
  throw std::invalid_argument("physics.mujoco: " + what);
}

Eigen::Vector3d vec(const Vec3& v) {
  return {v[0], v[1], v[2]};
}

Eigen::Quaterniond quat(const Quaternion& q) {
  return Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
}

// Writes numbers separated by spaces, exactly (17 significant digits).
class Attr {
 public:
  template <typename... T>
  explicit Attr(T... values) {
    out_.precision(17);
    ((out_ << (out_.tellp() > 0 ? " " : "") << values), ...);
  }
  std::string str() const { return '"' + out_.str() + '"'; }

 private:
  std::ostringstream out_;
};

std::string xyz(const Eigen::Vector3d& v) {
  return Attr(v.x(), v.y(), v.z()).str();
}

std::string wxyz(const Eigen::Quaterniond& q) {
  return Attr(q.w(), q.x(), q.y(), q.z()).str();
}

}  // namespace

std::string body_name(size_t i) {
  return "b" + std::to_string(i);
}

std::string robot_mjcf(const RobotInstance& robot, const PhysicsSettings& settings,
                       const MujocoParameters& p) {
  const size_t n = robot.bodies.size();
  if (n == 0) refuse("robot '" + robot.name + "' has no bodies");
  for (const BodyInstance& body : robot.bodies) {
    const bool positive = body.mass > 0.0 && std::isfinite(body.mass) && body.size[0] > 0.0 &&
                          body.size[1] > 0.0 && body.size[2] > 0.0;
    if (!positive) refuse("body '" + body.name + "': mass and every size must be > 0");
    // Not implemented here yet: refused rather than simulated as a different robot.
    if (body.shape != BodyShape::kBox) refuse("body '" + body.name + "': only box shapes are supported");
    if (body.inertia) refuse("body '" + body.name + "': a robot file's own inertia is not supported");
  }
  if (robot.self_collision) refuse("robot '" + robot.name + "': self_collision is not supported");
  for (const JointInstance& joint : robot.joints) {
    if (joint.held) refuse("joint '" + joint.name + "': held joints are not supported");
    if (joint.cyclic) refuse("joint '" + joint.name + "': cyclic joints are not supported");
  }
  std::vector<int> held_by(n, -1);  // the joint whose child the body is
  std::vector<std::vector<size_t>> children(n);
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    const JointInstance& joint = robot.joints[j];
    const auto valid = [n](int b) { return b >= 0 && static_cast<size_t>(b) < n; };
    if (!valid(joint.parent) || !valid(joint.child) || joint.parent == joint.child) {
      refuse("joint '" + joint.name + "': parent and child must be two different body indices");
    }
    if (held_by[static_cast<size_t>(joint.child)] >= 0) {
      refuse("joint '" + joint.name + "' closes a loop: its child already hangs from a joint");
    }
    held_by[static_cast<size_t>(joint.child)] = static_cast<int>(j);
    children[static_cast<size_t>(joint.parent)].push_back(static_cast<size_t>(joint.child));
  }
  const bool self = p.self_collision;
  // Buffers sized for the robot (MuJoCo 2.2 allocates them up front, some quadratic in njmax):
  // 4 contacts per box and ground, or per pair of boxes, and 4 pyramid rows per contact.
  const size_t contacts = 4 * n * (self ? n : 1);
  std::ostringstream xml;
  xml.precision(17);
  xml << "<mujoco model=\""
      << "robot"
      << "\">\n<compiler angle=\"radian\"/>\n"
      << "<size nconmax=\"" << contacts << "\" njmax=\"" << 4 * contacts + 2 * robot.joints.size()
      << "\"/>\n"
      << "<option timestep=" << Attr(settings.step).str()
      << " gravity=" << Attr(0.0, 0.0, settings.gravity).str() << " cone=\"" << p.cone
      << "\" iterations=\"" << p.solver_iterations << "\" noslip_iterations=\""
      << p.noslip_iterations << "\"/>\n"
      << "<default><geom friction=" << Attr(p.friction, 0.005, 0.0001).str()
      << " solref=" << Attr(p.contact_timeconst, p.contact_dampratio).str()
      << "/><joint solreflimit=" << Attr(p.limit_timeconst, 1.0).str()
      << " solimplimit=\"0.99 0.999 0.001\"/></default>\n<worldbody>\n"
      << "<geom name=\"ground\" type=\"plane\" size=\"0 0 1\" contype=\"1\" conaffinity=\"2\"/>\n";
  // Collision bits: the plane (1) meets ground-colliding boxes (2); with self-collision every
  // robot box (2 or 4) also meets every other (affinity 6).
  size_t emitted = 0;
  const std::function<void(size_t, const Eigen::Vector3d&, const Eigen::Quaterniond&)> emit =
      [&](size_t b, const Eigen::Vector3d& parent_p, const Eigen::Quaterniond& parent_q) {
        ++emitted;
        const BodyInstance& body = robot.bodies[b];
        const Eigen::Vector3d pos = vec(body.pose.position);
        const Eigen::Quaterniond q = quat(body.pose.orientation);
        const Eigen::Quaterniond inverse = q.conjugate();
        xml << "<body name=\"" << body_name(b)
            << "\" pos=" << xyz(parent_q.conjugate() * (pos - parent_p))
            << " quat=" << wxyz(parent_q.conjugate() * q) << ">\n";
        const int j = held_by[b];
        if (j < 0) {
          xml << "<freejoint/>\n";
        } else if (!robot.joints[static_cast<size_t>(j)].locked) {
          const JointInstance& joint = robot.joints[static_cast<size_t>(j)];
          const bool hinge = joint.type == JointType::kRevolute;
          const bool limited = hinge ? joint.lower > -kPi || joint.upper < kPi
                                     : std::isfinite(joint.lower) || std::isfinite(joint.upper);
          xml << "<joint name=\"j" << j << "\" type=\"" << (hinge ? "hinge" : "slide")
              << "\" pos=" << xyz(inverse * (vec(joint.anchor) - pos))
              << " axis=" << xyz(inverse * vec(joint.axis).normalized());
          if (limited) {
            xml << " limited=\"true\" range="
                << Attr(std::max(joint.lower, -1e10), std::min(joint.upper, 1e10)).str();
          }
          xml << "/>\n";
        }
        const bool ground = body.collides_with_ground;
        xml << "<geom type=\"box\" size="
            << Attr(body.size[0] / 2, body.size[1] / 2, body.size[2] / 2).str()
            << " mass=" << Attr(body.mass).str() << " contype=\""
            << (ground ? 2
                : self ? 4
                       : 0)
            << "\" conaffinity=\"" << (self ? 6 : 0) << "\"/>\n";
        for (size_t c : children[b]) emit(c, pos, q);
        xml << "</body>\n";
      };
  for (size_t b = 0; b < n; ++b) {
    if (held_by[b] < 0) emit(b, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  }
  if (emitted != n) refuse("the joints of robot '" + robot.name + "' form a loop");
  for (const TargetRange& c : robot.controlled) {
    if (c.joint < 0 || static_cast<size_t>(c.joint) >= robot.joints.size()) {
      refuse("controlled joint index " + std::to_string(c.joint) + " is not a joint");
    }
  }
  xml << "</worldbody>\n</mujoco>\n";
  return xml.str();
}

ModelPointer compile_mjcf(const std::string& xml) {
  const auto vfs = std::make_unique<mjVFS>();  // 2 MB of file names: not on the stack
  mj_defaultVFS(vfs.get());
  const char* const file = "robot.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(xml.size())) != 0) {
    refuse("cannot make the model file in MuJoCo's virtual file system");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), file)], xml.data(), xml.size());
  char error[1000] = "";
  ModelPointer model(mj_loadXML(file, vfs.get(), error, sizeof error));
  mj_deleteVFS(vfs.get());
  if (!model) refuse(std::string("MuJoCo cannot compile the robot: ") + error);
  return model;
}

std::shared_ptr<const mjModel> ModelCache::get(const std::string& xml) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (const auto it = models_.find(xml); it != models_.end()) return it->second;
  }
  std::shared_ptr<const mjModel> model = compile_mjcf(xml);  // outside the lock
  const std::lock_guard<std::mutex> lock(mutex_);
  if (models_.emplace(xml, model).second) order_.push_back(xml);
  if (order_.size() > 16) {
    models_.erase(order_.front());
    order_.erase(order_.begin());
  }
  return models_.at(xml);
}

}  // namespace morphodev::mujoco
