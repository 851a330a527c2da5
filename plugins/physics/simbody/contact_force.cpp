#include "contact_force.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace morphodev::simbody {

ContactForce::ContactForce(const ContactMaterial& material) : material_(material) {
  const double k = 0.5 * std::pow(material.stiffness, 2.0 / 3.0);
  hertz_ = 4.0 / 3.0 * k * std::sqrt(material.radius * k);
}

void ContactForce::add_sphere(const SimTK::MobilizedBody& body, const SimTK::Vec3& centre) {
  for (BodySpheres& group : spheres_) {
    if (group.body.getMobilizedBodyIndex() == body.getMobilizedBodyIndex()) {
      group.centres.push_back(centre);
      return;
    }
  }
  spheres_.push_back(BodySpheres{body, {centre}});
}

int ContactForce::add_box(const ContactBox& box) {
  boxes_.push_back(box);
  return static_cast<int>(boxes_.size()) - 1;
}

template <class Visit>
bool ContactForce::ground_contacts(const SimTK::State& state, const BodySpheres& group,
                                   Visit&& visit) const {
  const double r = material_.radius;
  const SimTK::Transform& x = group.body.getBodyTransform(state);
  const SimTK::SpatialVec* v = nullptr;  // read once, for the first sphere that touches
  for (const SimTK::Vec3& centre : group.centres) {
    const SimTK::Vec3 arm = x.R() * centre;  // centre relative to body origin, ground frame
    const double depth = r - (x.p()[2] + arm[2]);
    if (depth <= 0.0) continue;
    if (v == nullptr) v = &group.body.getBodyVelocity(state);
    const SimTK::Vec3 contact_arm = arm - SimTK::Vec3(0, 0, r);
    visit(depth, contact_arm, SimTK::Vec3((*v)[1] + (*v)[0] % contact_arm));
  }
  return v != nullptr;
}

void ContactForce::self_contacts(const SimTK::State& state, std::vector<SelfContact>& out) const {
  out.clear();
  const double r = material_.radius;
  for (const auto& [first, second] : pairs_) {
    for (int flip = 0; flip < 2; ++flip) {
      const int a = flip == 0 ? first : second;  // the spheres
      const int b = flip == 0 ? second : first;  // the box they may press into
      const ContactBox& spheres = boxes_[static_cast<size_t>(a)];
      const ContactBox& box = boxes_[static_cast<size_t>(b)];
      const SimTK::Transform x_a = spheres.body.getBodyTransform(state);
      const SimTK::Transform x_b = box.body.getBodyTransform(state) * box.frame;
      for (const SimTK::Vec3& corner : spheres.corners) {
        const SimTK::Vec3 p = ~x_b * (x_a * corner);  // sphere centre in the box frame
        SimTK::Vec3 q;
        for (int i = 0; i < 3; ++i) q[i] = std::clamp(p[i], -box.half[i], box.half[i]);
        const SimTK::Vec3 d = p - q;
        const double distance = d.norm();
        SelfContact c;
        c.sphere_box = a;
        c.box = b;
        SimTK::Vec3 n;
        if (distance > 0.0) {
          if (distance >= r) continue;
          c.depth = r - distance;
          n = d / distance;
        } else {  // the centre is inside: push out through the nearest face
          int face = 0;
          for (int i = 1; i < 3; ++i) {
            if (box.half[i] - std::abs(p[i]) < box.half[face] - std::abs(p[face])) face = i;
          }
          c.depth = r + box.half[face] - std::abs(p[face]);
          n = SimTK::Vec3(0);
          n[face] = p[face] >= 0.0 ? 1.0 : -1.0;
          q[face] = n[face] * box.half[face];
        }
        c.point = x_b * q;
        c.normal = x_b.R() * n;
        out.push_back(c);
      }
    }
  }
}

SimTK::Vec3 ContactForce::force(double depth, const SimTK::Vec3& normal,
                                const SimTK::Vec3& velocity) const {
  const double rate = -dot(velocity, normal);
  const double f =
      std::max(0.0, hertz_ * depth * std::sqrt(depth) * (1.0 + 1.5 * material_.dissipation * rate));
  SimTK::Vec3 total = f * normal;
  const SimTK::Vec3 slip_velocity = velocity - dot(velocity, normal) * normal;
  const double slip = slip_velocity.norm();
  if (f > 0.0 && slip > 0.0) {
    const double friction =
        f * (material_.friction * std::min(slip / material_.transition_velocity, 1.0) +
             material_.viscous_friction * slip);
    total -= friction * slip_velocity / slip;
  }
  return total;
}

void ContactForce::calcForce(const SimTK::State& state,
                             SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                             SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  if (!pairs_.empty()) {
    self_contacts(state, scratch_);
    for (const SelfContact& c : scratch_) {
      const SimTK::MobilizedBody& a = boxes_[static_cast<size_t>(c.sphere_box)].body;
      const SimTK::MobilizedBody& b = boxes_[static_cast<size_t>(c.box)].body;
      const SimTK::Vec3 va =
          a.findStationVelocityInGround(state, a.findStationAtGroundPoint(state, c.point));
      const SimTK::Vec3 vb =
          b.findStationVelocityInGround(state, b.findStationAtGroundPoint(state, c.point));
      const SimTK::Vec3 f = force(c.depth, c.normal, va - vb);
      a.applyForceToBodyPoint(state, a.findStationAtGroundPoint(state, c.point), f, body_forces);
      b.applyForceToBodyPoint(state, b.findStationAtGroundPoint(state, c.point), -f, body_forces);
    }
  }
  for (const BodySpheres& group : spheres_) {
    SimTK::SpatialVec total(SimTK::Vec3(0), SimTK::Vec3(0));
    const bool touching = ground_contacts(
        state, group,
        [&](double depth, const SimTK::Vec3& contact_arm, const SimTK::Vec3& velocity) {
          const double rate = -velocity[2];
          const double normal = std::max(
              0.0, hertz_ * depth * std::sqrt(depth) * (1.0 + 1.5 * material_.dissipation * rate));
          if (normal == 0.0) return;
          SimTK::Vec3 force(0, 0, normal);
          const double slip = std::sqrt(velocity[0] * velocity[0] + velocity[1] * velocity[1]);
          if (slip > 0.0) {
            const double friction =
                normal * (material_.friction * std::min(slip / material_.transition_velocity, 1.0) +
                          material_.viscous_friction * slip);
            force[0] = -friction * velocity[0] / slip;
            force[1] = -friction * velocity[1] / slip;
          }
          total[0] += contact_arm % force;
          total[1] += force;
        });
    if (touching) body_forces[group.body.getMobilizedBodyIndex()] += total;
  }
}

void ContactForce::linearize(const SimTK::State& state, std::vector<ContactJacobian>& out) const {
  out.clear();
  if (!pairs_.empty()) {
    self_contacts(state, scratch_);
    for (const SelfContact& c : scratch_) {
      const SimTK::MobilizedBody& a = boxes_[static_cast<size_t>(c.sphere_box)].body;
      const SimTK::MobilizedBody& b = boxes_[static_cast<size_t>(c.box)].body;
      const SimTK::Vec3 sa = a.findStationAtGroundPoint(state, c.point);
      const SimTK::Vec3 sb = b.findStationAtGroundPoint(state, c.point);
      const SimTK::Vec3 v =
          a.findStationVelocityInGround(state, sa) - b.findStationVelocityInGround(state, sb);
      const double rate = -dot(v, c.normal);
      const double scale = 1.0 + 1.5 * material_.dissipation * rate;
      if (scale <= 0.0) continue;
      const double sqrt_depth = std::sqrt(c.depth);
      const double elastic = hertz_ * c.depth * sqrt_depth;
      const double slip = (v - dot(v, c.normal) * c.normal).norm();
      ContactJacobian j;
      j.body = a.getMobilizedBodyIndex();
      j.station = sa;
      j.other = b.getMobilizedBodyIndex();
      j.other_station = sb;
      j.normal = c.normal;
      j.normal_stiffness = 1.5 * hertz_ * sqrt_depth * scale;
      j.normal_damping = 1.5 * material_.dissipation * elastic;
      j.tangent_damping = elastic * scale *
                          (material_.friction / std::max(slip, material_.transition_velocity) +
                           material_.viscous_friction);
      out.push_back(j);
    }
  }
  for (const BodySpheres& group : spheres_) {
    const SimTK::Rotation& rotation = group.body.getBodyTransform(state).R();
    ground_contacts(
        state, group,
        [&](double depth, const SimTK::Vec3& contact_arm, const SimTK::Vec3& velocity) {
          const double rate = -velocity[2];
          const double scale = 1.0 + 1.5 * material_.dissipation * rate;
          if (scale <= 0.0) return;
          const double sqrt_depth = std::sqrt(depth);
          const double elastic = hertz_ * depth * sqrt_depth;
          const double normal = elastic * scale;
          const double slip = std::sqrt(velocity[0] * velocity[0] + velocity[1] * velocity[1]);
          ContactJacobian j;
          j.body = group.body.getMobilizedBodyIndex();
          j.station = ~rotation * contact_arm;
          j.normal_stiffness = 1.5 * hertz_ * sqrt_depth * scale;
          j.normal_damping = 1.5 * material_.dissipation * elastic;
          j.tangent_damping =
              normal * (material_.friction / std::max(slip, material_.transition_velocity) +
                        material_.viscous_friction);
          out.push_back(j);
        });
  }
}

}  // namespace morphodev::simbody
