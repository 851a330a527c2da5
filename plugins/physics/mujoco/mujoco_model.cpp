#include "mujoco_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "morphodev/rotation.hpp"

namespace morphodev::mujoco {

namespace {

constexpr double kPi = 3.14159265358979323846;

[[noreturn]] void refuse(const std::string& what) {
  throw std::invalid_argument("physics.mujoco: " + what);
}

// The point x in the frame at `origin` turned by `frame`.
Vec3 local(const Quaternion& frame, const Vec3& origin, const Vec3& x) {
  return rotate(conjugate(frame), {x[0] - origin[0], x[1] - origin[1], x[2] - origin[2]});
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

template <typename V>
std::string xyz(const V& v) {
  return Attr(v[0], v[1], v[2]).str();
}

std::string wxyz(const Quaternion& q) {
  return Attr(q[0], q[1], q[2], q[3]).str();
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
  const bool self = robot.self_collision;
  size_t ground = 0;
  for (const BodyInstance& body : robot.bodies) ground += body.collides_with_ground ? 1 : 0;
  // Buffers sized for the robot (MuJoCo 2.2 allocates them up front, some quadratic in njmax):
  // 4 contacts per ground-colliding body, 8 more per body with self-collision, 4 pyramid rows
  // per contact.
  const size_t contacts = 4 * ground + (self ? 8 * n : 0);
  std::ostringstream xml;
  std::ostringstream custom;  // each body's principal moments (see compile_mjcf)
  xml.precision(17);
  xml << "<mujoco model=\"robot\">\n<compiler angle=\"radian\" balanceinertia=\"true\"/>\n"
      << "<size nconmax=\"" << contacts << "\" njmax=\"" << 4 * contacts + 2 * robot.joints.size()
      << "\"/>\n"
      << "<option timestep=" << Attr(settings.step).str()
      << " gravity=" << Attr(0.0, 0.0, settings.gravity).str() << " cone=\"" << p.cone
      << "\" iterations=\"" << p.solver_iterations << "\" noslip_iterations=\""
      << p.noslip_iterations << "\"><flag filterparent=\"disable\"/></option>\n"
      << "<default><geom friction=" << Attr(p.friction, 0.005, 0.0001).str()
      << " solref=" << Attr(p.contact_timeconst, p.contact_dampratio).str()
      << "/><joint solreflimit=" << Attr(p.limit_timeconst, 1.0).str()
      << " solimplimit=\"0.99 0.999 0.001\"/></default>\n<worldbody>\n"
      << "<geom name=\"ground\" type=\"plane\" size=\"0 0 1\" contype=\"1\" conaffinity=\"2\"/>\n";
  // Collision bits: the plane (1) meets ground-colliding geoms (2); with self-collision every
  // robot geom (2 or 4) also meets every other (affinity 6), but for the excluded pairs.
  size_t emitted = 0;
  const std::function<void(size_t, const Vec3&, const Quaternion&)> emit =
      [&](size_t b, const Vec3& parent_p, const Quaternion& parent_q) {
        ++emitted;
        const BodyInstance& body = robot.bodies[b];
        const Vec3& pos = body.pose.position;
        const Quaternion& q = body.pose.orientation;
        xml << "<body name=\"" << body_name(b) << "\" pos=" << xyz(local(parent_q, parent_p, pos))
            << " quat=" << wxyz(multiply(conjugate(parent_q), q)) << ">\n";
        const int j = held_by[b];
        if (j < 0) {
          xml << "<freejoint/>\n";
        } else if (!robot.joints[static_cast<size_t>(j)].locked) {
          const JointInstance& joint = robot.joints[static_cast<size_t>(j)];
          const bool hinge = joint.type == JointType::kRevolute;
          const bool limited =
              !joint.cyclic && (hinge ? joint.lower > -kPi || joint.upper < kPi
                                      : std::isfinite(joint.lower) || std::isfinite(joint.upper));
          xml << "<joint name=\"j" << j << "\" type=\"" << (hinge ? "hinge" : "slide")
              << "\" pos=" << xyz(local(q, pos, joint.anchor))
              << " axis=" << xyz(rotate(conjugate(q), joint.axis)) << " limited=\""
              << (limited ? "true" : "false") << "\"";
          if (limited) {
            xml << " range="
                << Attr(std::max(joint.lower, -1e10), std::min(joint.upper, 1e10)).str();
          }
          // A held joint's servo is explicit, k_v (v* - v); the armature h k_v on its degree of
          // freedom makes that step the implicit one, also for the contact solver.
          const double kv = hinge ? p.servo_velocity_gain : p.servo_velocity_gain_linear;
          if (joint.held) xml << " armature=" << Attr(settings.step * kv).str();
          xml << "/>\n";
        }
        // The inertia about the centre of mass in its principal frame.
        const InertiaTensor t = body_inertia(body);
        Eigen::Matrix3d tensor;
        tensor << t[0], t[3], t[4], t[3], t[1], t[5], t[4], t[5], t[2];
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> principal(tensor);
        Eigen::Matrix3d axes = principal.eigenvectors();
        if (axes.determinant() < 0) axes.col(0) *= -1.0;
        const Eigen::Vector3d moments = principal.eigenvalues();
        const Eigen::Quaterniond r(axes);
        xml << "<inertial pos=\"0 0 0\" quat=" << wxyz({r.w(), r.x(), r.y(), r.z()})
            << " mass=" << Attr(body.mass).str() << " diaginertia=" << xyz(moments) << "/>\n";
        custom << "<numeric name=\"" << body_name(b) << "\" data=" << xyz(moments) << "/>\n";
        const bool cylinder = body.shape == BodyShape::kCylinder;
        const int type = body.collides_with_ground ? 2 : self ? 4 : 0;
        const Vec3& e = body.size;
        xml << "<geom type=\"" << (cylinder ? "cylinder" : "box") << "\" size="
            << (cylinder ? Attr(e[0] / 2, e[2] / 2) : Attr(e[0] / 2, e[1] / 2, e[2] / 2)).str()
            << " contype=\"" << type << "\" conaffinity=\"" << (self ? 6 : 0) << "\"/>\n";
        for (size_t c : children[b]) emit(c, pos, q);
        xml << "</body>\n";
      };
  for (size_t b = 0; b < n; ++b) {
    if (held_by[b] < 0) emit(b, {0.0, 0.0, 0.0}, kIdentityRotation);
  }
  if (emitted != n) refuse("the joints of robot '" + robot.name + "' form a loop");
  for (const TargetRange& c : robot.controlled) {
    if (c.joint < 0 || static_cast<size_t>(c.joint) >= robot.joints.size()) {
      refuse("controlled joint index " + std::to_string(c.joint) + " is not a joint");
    }
  }
  xml << "</worldbody>\n<contact>\n";
  for (const auto& [a, b] : robot.collision_exclusions) {
    xml << "<exclude body1=\"" << body_name(static_cast<size_t>(a)) << "\" body2=\""
        << body_name(static_cast<size_t>(b)) << "\"/>\n";
  }
  xml << "</contact>\n<custom>\n" << custom.str() << "</custom>\n</mujoco>\n";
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
  // The compiler balances moments that break A + B >= C (the scene's torso does); restore the
  // robot's own moments from the numeric fields named after the bodies, then the derived
  // constants.
  for (int k = 0; k < model->nnumeric; ++k) {
    const int body = mj_name2id(model.get(), mjOBJ_BODY, model->names + model->name_numericadr[k]);
    if (body < 0 || model->numeric_size[k] != 3) continue;
    std::copy_n(model->numeric_data + model->numeric_adr[k], 3, model->body_inertia + 3 * body);
  }
  mjData* data = mj_makeData(model.get());
  mj_setConst(model.get(), data);
  mj_deleteData(data);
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
