#pragma once

/// @file
/// Hunt-Crossley contact between corner spheres of the robot's boxes and the ground plane z = 0,
/// all spheres in one Simbody force element.

#include <utility>
#include <vector>

#include <Simbody.h>

namespace morphodev::simbody {

/// One contact sphere fixed on a body.
struct ContactSphere {
  /// The body carrying the sphere.
  SimTK::MobilizedBody body;
  /// Sphere centre in the body frame.
  SimTK::Vec3 centre;
};

/// Material of the contact, same meaning as Simbody's SmoothSphereHalfSpaceForce parameters.
struct ContactMaterial {
  /// Sphere radius in m.
  double radius = 0.002;
  /// Plane-strain modulus E in N/m^2.
  double stiffness = 2e7;
  /// Hunt-Crossley dissipation c in s/m.
  double dissipation = 1.0;
  /// Coulomb friction coefficient.
  double friction = 1.0;
  /// Viscous friction in s/m.
  double viscous_friction = 0.0;
  /// Slip speed below which friction grows linearly with slip.
  double transition_velocity = 0.05;
};

/// A box of the robot that other bodies' spheres can touch (self-collision).
struct ContactBox {
  /// The Simbody body carrying the box.
  SimTK::MobilizedBody body;
  /// Pose of the box centre in that body's frame.
  SimTK::Transform frame;
  /// Half extents.
  SimTK::Vec3 half;
  /// Sphere centres at the box's 8 corners, in the body frame.
  std::vector<SimTK::Vec3> corners;
};

/// Local linearisation of one active contact, for a linearly implicit integrator.
struct ContactJacobian {
  /// Body index of the sphere.
  SimTK::MobilizedBodyIndex body;
  /// Contact point in the body frame.
  SimTK::Vec3 station;
  /// The body touched (Ground for the ground plane).
  SimTK::MobilizedBodyIndex other = SimTK::GroundIndex;
  /// The contact point in the other body's frame.
  SimTK::Vec3 other_station{0};
  /// Contact normal (world), from the other body towards the sphere.
  SimTK::Vec3 normal{0, 0, 1};
  /// d(normal force)/d(penetration) in N/m.
  double normal_stiffness = 0.0;
  /// d(normal force)/d(penetration rate) in N s/m.
  double normal_damping = 0.0;
  /// Friction force per unit slip speed in N s/m (secant slope).
  double tangent_damping = 0.0;
};

/// The force element. Normal force f = (4/3) k sqrt(R k) x^1.5 (1 + 1.5 c xdot), k = E^(2/3)/2,
/// never pulling; friction f_t = f (mu min(s/v_t, 1) + mu_v s) opposing the slip of speed s.
class ContactForce final : public SimTK::Force::Custom::Implementation {
 public:
  /// Contacts made of one material.
  explicit ContactForce(const ContactMaterial& material);

  /// Adds a sphere.
  void add_sphere(const SimTK::MobilizedBody& body, const SimTK::Vec3& centre);

  /// Adds a box for self-collision; returns its index.
  int add_box(const ContactBox& box);

  /// Lets the corner spheres of box a touch box b and those of b touch a.
  void add_pair(int a, int b) { pairs_.emplace_back(a, b); }

  /// Number of spheres.
  int size() const { return static_cast<int>(spheres_.size()); }

  /// The linearisation of every sphere touching the ground in this state (realised to
  /// Velocity).
  void linearize(const SimTK::State& state, std::vector<ContactJacobian>& out) const;

  /// Simbody callback: adds the contact forces.
  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const override;

  /// Simbody callback: the elastic energy is not tracked.
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  /// Spheres grouped per body so each body's pose is read once.
  struct BodySpheres {
    SimTK::MobilizedBody body;
    std::vector<SimTK::Vec3> centres;
  };
  /// One sphere of one box pressing into another box.
  struct SelfContact {
    int sphere_box = 0;
    int box = 0;
    SimTK::Vec3 point;   // on the touched box's surface, world
    SimTK::Vec3 normal;  // world, from the touched box towards the sphere
    double depth = 0.0;
  };
  /// Every sphere-box penetration of the allowed pairs in this state (realised to Position).
  void self_contacts(const SimTK::State& state, std::vector<SelfContact>& out) const;
  /// Calls visit(depth, contact_arm, velocity) for every sphere of the group below the ground
  /// plane: its penetration, the contact point relative to the body origin (ground frame) and
  /// that point's velocity; returns whether any sphere touched (realised to Velocity).
  template <class Visit>
  bool ground_contacts(const SimTK::State& state, const BodySpheres& group, Visit&& visit) const;
  /// Hertz, Hunt-Crossley and friction force on the sphere for a penetration depth, normal and
  /// relative velocity at the contact point.
  SimTK::Vec3 force(double depth, const SimTK::Vec3& normal, const SimTK::Vec3& velocity) const;

  ContactMaterial material_;
  double hertz_ = 0.0;  // (4/3) k sqrt(R k)
  std::vector<BodySpheres> spheres_;
  std::vector<ContactBox> boxes_;
  std::vector<std::pair<int, int>> pairs_;
  mutable std::vector<SelfContact> scratch_;
};

}  // namespace morphodev::simbody
