#include "simbody_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace morphodev::simbody {
namespace {

SimTK::Vec3 to_simtk(const Vec3& v) {
  return SimTK::Vec3(v[0], v[1], v[2]);
}

SimTK::Transform start_transform(const BodyInstance& body) {
  const Quaternion& q = body.pose.orientation;
  return SimTK::Transform(SimTK::Rotation(SimTK::Quaternion(q[0], q[1], q[2], q[3])),
                          to_simtk(body.pose.position));
}

/// An inertia taken as given (the sum below is physical: every part is).
struct UncheckedInertia : SimTK::Inertia {
  explicit UncheckedInertia(const SimTK::SymMat33& m) { I_OF_F = m; }
};

/// The body's inertia made physical for Simbody, whose checks (active in Debian's build) refuse
/// a tensor whose diagonal breaks the triangle inequality, as the study's scene's do: a moment
/// larger than the sum of the other two is lowered to that sum.
InertiaTensor physical_inertia(const BodyInstance& body) {
  InertiaTensor t = body_inertia(body);
  for (int i = 0; i < 3; ++i) {
    const double others = t[(i + 1) % 3] + t[(i + 2) % 3];
    if (t[i] > others) t[i] = others;
  }
  return t;
}

void check_body(const BodyInstance& body, size_t index) {
  const std::string where = "body " + std::to_string(index) + " '" + body.name + "'";
  if (!(body.mass > 0.0) || !std::isfinite(body.mass)) {
    throw std::invalid_argument(where + ": mass must be positive");
  }
  for (double extent : body.size) {
    if (!(extent > 0.0) || !std::isfinite(extent)) {
      throw std::invalid_argument(where + ": box size must be positive");
    }
  }
  const Quaternion& q = body.pose.orientation;
  const double norm = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  if (!(norm > 1e-12) || !std::isfinite(norm)) {
    throw std::invalid_argument(where + ": orientation is not a rotation");
  }
}

/// Order in which bodies are created: parents before children; for every body except the root
/// the index of the joint that mobilises it.
std::vector<int> joint_of_body(const RobotInstance& robot) {
  const int n = static_cast<int>(robot.bodies.size());
  std::vector<int> joint_of(static_cast<size_t>(n), -1);
  for (size_t j = 0; j < robot.joints.size(); ++j) {
    const JointInstance& joint = robot.joints[j];
    const std::string where = "joint " + std::to_string(j) + " '" + joint.name + "'";
    if (joint.parent < 0 || joint.parent >= n || joint.child < 0 || joint.child >= n) {
      throw std::invalid_argument(where + ": parent or child is not a body of the robot");
    }
    if (joint.child == 0) throw std::invalid_argument(where + ": the root body cannot be a child");
    if (joint.parent == joint.child)
      throw std::invalid_argument(where + ": joins a body to itself");
    if (joint_of[static_cast<size_t>(joint.child)] != -1) {
      throw std::invalid_argument(where + ": its child already has a parent joint");
    }
    joint_of[static_cast<size_t>(joint.child)] = static_cast<int>(j);
    const Vec3& a = joint.axis;
    const double length = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(length > 1e-9) || !std::isfinite(length)) {
      throw std::invalid_argument(where + ": axis has no direction");
    }
    if (!(joint.lower <= joint.upper)) {
      throw std::invalid_argument(where + ": lower limit above upper limit");
    }
  }
  return joint_of;
}

/// Bodies in an order where every parent comes before its children.
std::vector<size_t> creation_order(const RobotInstance& robot, const std::vector<int>& joint_of) {
  const size_t n = robot.bodies.size();
  std::vector<size_t> order{0};
  std::vector<bool> placed(n, false);
  placed[0] = true;
  while (order.size() < n) {
    bool progress = false;
    for (size_t b = 1; b < n; ++b) {
      if (placed[b]) continue;
      const int j = joint_of[b];
      if (j < 0) {
        throw std::invalid_argument("body " + std::to_string(b) + " '" + robot.bodies[b].name +
                                    "' is not the child of any joint");
      }
      if (!placed[static_cast<size_t>(robot.joints[static_cast<size_t>(j)].parent)]) continue;
      placed[b] = true;
      order.push_back(b);
      progress = true;
    }
    if (!progress) throw std::invalid_argument("the joints do not form a tree rooted at body 0");
  }
  return order;
}

/// Sphere centres in the body frame: each corner pulled inside by the radius, so the spheres
/// touch the box faces. With bottom_corners, the 4 corners lowest in the world at the start.
std::vector<SimTK::Vec3> sphere_centres(const BodyInstance& body, const SimbodyParameters& p) {
  const SimTK::Vec3 half = to_simtk(body.size) / 2.0;
  const double r = p.contact_sphere_radius;
  const SimTK::Rotation rotation = start_transform(body).R();
  std::vector<std::pair<double, SimTK::Vec3>> corners;
  for (int i = 0; i < 8; ++i) {
    SimTK::Vec3 c;
    for (int axis = 0; axis < 3; ++axis) {
      const double sign = ((i >> axis) & 1) != 0 ? 1.0 : -1.0;
      c[axis] = sign * std::max(half[axis] - r, 0.0);
    }
    corners.emplace_back((rotation * c)[2], c);
  }
  std::stable_sort(corners.begin(), corners.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first - 1e-12; });
  const size_t count = p.contact_spheres == ContactSpheres::kAllCorners ? 8 : 4;
  std::vector<SimTK::Vec3> centres;
  for (size_t i = 0; i < count; ++i) centres.push_back(corners[i].second);
  return centres;
}

void add_contacts(SimbodyModel& model, const SimTK::MobilizedBody& mobod,
                  const SimTK::Transform& offset, const BodyInstance& body,
                  const SimbodyParameters& p) {
  // The half space is x > 0 of its frame: turn +x to point down, into the ground z < 0.
  const SimTK::Transform ground_frame(SimTK::Rotation(SimTK::Pi / 2, SimTK::YAxis), SimTK::Vec3(0));
  for (const SimTK::Vec3& local : sphere_centres(body, p)) {
    const SimTK::Vec3 centre = offset * local;
    model.contact_model->add_sphere(mobod, centre);
    ++model.contact_spheres;
    if (p.contact_model != ContactModel::kSmoothSphereHalfSpace) continue;
    SimTK::SmoothSphereHalfSpaceForce contact(model.forces);
    contact.setContactSphereBody(mobod);
    contact.setContactSphereLocationInBody(centre);
    contact.setContactSphereRadius(p.contact_sphere_radius);
    contact.setContactHalfSpaceBody(model.matter.Ground());
    contact.setContactHalfSpaceFrame(ground_frame);
    contact.setParameters(p.stiffness, p.dissipation, p.friction, p.friction, p.viscous_friction,
                          p.transition_velocity, p.constant_contact_force, p.hertz_smoothing,
                          p.hunt_crossley_smoothing);
  }
}

/// Self-collision: spheres at the 8 corners of each body's box (a cylinder: its bounding box)
/// against the boxes of every body it may collide with.
void add_self_contacts(SimbodyModel& model, const RobotInstance& robot,
                       const SimbodyParameters& p) {
  if (p.contact_model != ContactModel::kHuntCrossley) {
    throw std::invalid_argument(
        "self-collision needs contact_model \"hunt_crossley\" (the corner-sphere element)");
  }
  const double r = p.contact_sphere_radius;
  for (size_t b = 0; b < robot.bodies.size(); ++b) {
    ContactBox box;
    box.body = model.bodies[b];
    box.frame = model.offsets[b];
    box.half = to_simtk(robot.bodies[b].size) / 2.0;
    for (int i = 0; i < 8; ++i) {
      SimTK::Vec3 c;
      for (int axis = 0; axis < 3; ++axis) {
        const double sign = ((i >> axis) & 1) != 0 ? 1.0 : -1.0;
        c[axis] = sign * std::max(box.half[axis] - r, 0.0);
      }
      box.corners.push_back(box.frame * c);
    }
    model.contact_model->add_box(box);
  }
  for (size_t a = 0; a < robot.bodies.size(); ++a) {
    for (size_t b = a + 1; b < robot.bodies.size(); ++b) {
      const bool same_body =
          model.bodies[a].getMobilizedBodyIndex() == model.bodies[b].getMobilizedBodyIndex();
      if (!same_body && bodies_collide(robot, int(a), int(b))) {
        model.contact_model->add_pair(int(a), int(b));
      }
    }
  }
}

}  // namespace

std::unique_ptr<SimbodyModel> build_model(const RobotInstance& robot,
                                          const PhysicsSettings& settings,
                                          const SimbodyParameters& params) {
  if (robot.bodies.empty()) throw std::invalid_argument("robot has no bodies");
  for (size_t b = 0; b < robot.bodies.size(); ++b) check_body(robot.bodies[b], b);
  const std::vector<int> joint_of = joint_of_body(robot);

  auto model = std::make_unique<SimbodyModel>();
  model->system.setUseUniformBackground(true);
  SimTK::Force::Gravity(model->forces, model->matter, SimTK::Vec3(0, 0, settings.gravity));
  model->servos = new ServoForce();
  SimTK::Force::Custom(model->forces, model->servos);
  model->servo_velocity_gain = params.servo_velocity_gain;
  model->limit_stiffness = params.limit_stiffness;
  model->limit_dissipation = params.limit_dissipation;
  ContactMaterial material;
  material.radius = params.contact_sphere_radius;
  material.stiffness = params.stiffness;
  material.dissipation = params.dissipation;
  material.friction = params.friction;
  material.viscous_friction = params.viscous_friction;
  material.transition_velocity = params.transition_velocity;
  model->contact_model = new ContactForce(material);
  if (params.contact_model == ContactModel::kSmoothSphereHalfSpace) {
    model->contact_owner.reset(model->contact_model);
  } else {
    SimTK::Force::Custom(model->forces, model->contact_model);
  }

  const size_t n = robot.bodies.size();
  const std::vector<size_t> order = creation_order(robot, joint_of);
  // A body on a locked joint becomes part of its parent's Simbody body (its "host") when
  // merging; otherwise it gets a Weld mobilizer.
  std::vector<size_t> host(n);
  model->offsets.assign(n, SimTK::Transform());
  std::vector<SimTK::Transform> start(n);
  for (size_t b = 0; b < n; ++b) start[b] = start_transform(robot.bodies[b]);
  for (size_t b : order) {
    const int j = joint_of[b];
    host[b] = b;
    if (j >= 0 && params.merge_locked_joints && robot.joints[static_cast<size_t>(j)].locked) {
      host[b] = host[static_cast<size_t>(robot.joints[static_cast<size_t>(j)].parent)];
      model->offsets[b] = ~start[host[b]] * start[b];
    }
  }
  // Mass properties of each host, about its own origin (its box centre), in its frame.
  std::vector<double> mass(n, 0.0);
  std::vector<SimTK::Vec3> moment(n, SimTK::Vec3(0));
  std::vector<std::array<std::array<double, 3>, 3>> inertia(n, {{{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}});
  for (size_t b = 0; b < n; ++b) {
    const BodyInstance& body = robot.bodies[b];
    const InertiaTensor t = physical_inertia(body);
    const double own[3][3] = {{t[0], t[3], t[4]}, {t[3], t[1], t[5]}, {t[4], t[5], t[2]}};
    const SimTK::Rotation& r = model->offsets[b].R();
    const SimTK::Vec3& c = model->offsets[b].p();
    const size_t h = host[b];
    mass[h] += body.mass;
    moment[h] += body.mass * c;
    // R I R^T + m (|c|^2 1 - c c^T), the parallel axis theorem in the host frame.
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {
        double rotated = 0.0;
        for (int a = 0; a < 3; ++a) {
          for (int e = 0; e < 3; ++e) rotated += r[i][a] * own[a][e] * r[k][e];
        }
        const double shift =
            body.mass * ((i == k ? c[0] * c[0] + c[1] * c[1] + c[2] * c[2] : 0.0) - c[i] * c[k]);
        inertia[h][i][k] += rotated + shift;
      }
    }
  }
  auto host_body = [&](size_t h) {
    const auto& i = inertia[h];
    const SimTK::SymMat33 about_origin(i[0][0], i[0][1], i[1][1], i[0][2], i[1][2], i[2][2]);
    return SimTK::Body::Rigid(
        SimTK::MassProperties(mass[h], moment[h] / mass[h], UncheckedInertia(about_origin)));
  };

  model->bodies.resize(n);
  model->joints.resize(robot.joints.size());
  // The root floats freely; its coordinates are set from the start pose in set_start_state().
  model->bodies[0] = SimTK::MobilizedBody::Free(model->matter.Ground(), SimTK::Transform(),
                                                host_body(0), SimTK::Transform());
  for (size_t b : order) {
    if (b == 0) continue;
    const int j = joint_of[b];
    const JointInstance& joint = robot.joints[static_cast<size_t>(j)];
    ModelJoint& mj = model->joints[static_cast<size_t>(j)];
    mj.lower = joint.lower;
    mj.upper = joint.upper;
    if (host[b] != b) {
      mj.kind = MobilizerKind::kWeld;
      model->bodies[b] = model->bodies[host[b]];
      mj.child = model->bodies[b];
      continue;
    }
    const size_t parent_host = host[static_cast<size_t>(joint.parent)];
    const SimTK::UnitVec3 axis(to_simtk(joint.axis));
    // Pin turns about its frame's z, Slider moves along its frame's x.
    const bool slider = joint.type == JointType::kPrismatic;
    const SimTK::Transform x_gj(
        slider ? SimTK::Rotation(axis, SimTK::XAxis) : SimTK::Rotation(axis, SimTK::ZAxis),
        to_simtk(joint.anchor));
    const SimTK::Transform x_pf = ~start[parent_host] * x_gj;
    const SimTK::Transform x_bm = ~start[b] * x_gj;
    SimTK::MobilizedBody& parent = model->bodies[parent_host];
    if (joint.locked) {
      mj.kind = MobilizerKind::kWeld;
      model->bodies[b] = SimTK::MobilizedBody::Weld(parent, x_pf, host_body(b), x_bm);
    } else if (slider) {
      mj.kind = MobilizerKind::kSlider;
      model->bodies[b] = SimTK::MobilizedBody::Slider(parent, x_pf, host_body(b), x_bm);
    } else {
      mj.kind = MobilizerKind::kPin;
      model->bodies[b] = SimTK::MobilizedBody::Pin(parent, x_pf, host_body(b), x_bm);
    }
    mj.child = model->bodies[b];
    if (!joint.locked) {
      if (!joint.cyclic) {
        SimTK::Force::MobilityLinearStop(model->forces, mj.child, SimTK::MobilizerQIndex(0),
                                         params.limit_stiffness, params.limit_dissipation,
                                         joint.lower, joint.upper);
      }
      if (joint.servo.gain > 0.0 && joint.servo.max_effort > 0.0) {
        mj.servo = model->servos->add_channel(
            mj.child, joint.servo.max_effort,
            slider ? params.servo_velocity_gain_linear : params.servo_velocity_gain);
      }
    }
  }
  for (size_t b = 0; b < n; ++b) {
    if (robot.bodies[b].collides_with_ground) {
      add_contacts(*model, model->bodies[b], model->offsets[b], robot.bodies[b], params);
    }
  }
  if (robot.self_collision) add_self_contacts(*model, robot, params);
  model->system.realizeTopology();
  return model;
}

void set_start_state(const SimbodyModel& model, const RobotInstance& robot, SimTK::State& state) {
  const BodyInstance& root = robot.bodies[0];
  model.bodies[0].setQToFitTransform(state, start_transform(root));
  model.bodies[0].setUToFitLinearVelocity(state, to_simtk(root.initial_velocity));
  model.system.realize(state, SimTK::Stage::Velocity);
}

}  // namespace morphodev::simbody
