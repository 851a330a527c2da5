#include "contact_force.hpp"

#include <algorithm>
#include <cmath>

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

void ContactForce::calcForce(const SimTK::State& state,
                             SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                             SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const double r = material_.radius;
  for (const BodySpheres& group : spheres_) {
    const SimTK::Transform& x = group.body.getBodyTransform(state);
    const SimTK::SpatialVec* v = nullptr;
    SimTK::SpatialVec total(SimTK::Vec3(0), SimTK::Vec3(0));
    for (const SimTK::Vec3& centre : group.centres) {
      const SimTK::Vec3 arm = x.R() * centre;  // centre relative to body origin, ground frame
      const double depth = r - (x.p()[2] + arm[2]);
      if (depth <= 0.0) continue;
      if (v == nullptr) v = &group.body.getBodyVelocity(state);
      const SimTK::Vec3 contact_arm = arm - SimTK::Vec3(0, 0, r);
      const SimTK::Vec3 velocity = (*v)[1] + (*v)[0] % contact_arm;
      const double rate = -velocity[2];
      const double normal = std::max(
          0.0, hertz_ * depth * std::sqrt(depth) * (1.0 + 1.5 * material_.dissipation * rate));
      if (normal == 0.0) continue;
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
    }
    if (v != nullptr) body_forces[group.body.getMobilizedBodyIndex()] += total;
  }
}

void ContactForce::linearize(const SimTK::State& state, std::vector<ContactJacobian>& out) const {
  out.clear();
  const double r = material_.radius;
  for (const BodySpheres& group : spheres_) {
    const SimTK::Transform& x = group.body.getBodyTransform(state);
    const SimTK::SpatialVec* v = nullptr;
    for (const SimTK::Vec3& centre : group.centres) {
      const SimTK::Vec3 arm = x.R() * centre;
      const double depth = r - (x.p()[2] + arm[2]);
      if (depth <= 0.0) continue;
      if (v == nullptr) v = &group.body.getBodyVelocity(state);
      const SimTK::Vec3 contact_arm = arm - SimTK::Vec3(0, 0, r);
      const SimTK::Vec3 velocity = (*v)[1] + (*v)[0] % contact_arm;
      const double rate = -velocity[2];
      const double scale = 1.0 + 1.5 * material_.dissipation * rate;
      if (scale <= 0.0) continue;
      const double sqrt_depth = std::sqrt(depth);
      const double elastic = hertz_ * depth * sqrt_depth;
      const double normal = elastic * scale;
      const double slip = std::sqrt(velocity[0] * velocity[0] + velocity[1] * velocity[1]);
      ContactJacobian j;
      j.body = group.body.getMobilizedBodyIndex();
      j.station = ~x.R() * contact_arm;
      j.normal_stiffness = 1.5 * hertz_ * sqrt_depth * scale;
      j.normal_damping = 1.5 * material_.dissipation * elastic;
      j.tangent_damping =
          normal * (material_.friction / std::max(slip, material_.transition_velocity) +
                    material_.viscous_friction);
      out.push_back(j);
    }
  }
}

}  // namespace morphodev::simbody
