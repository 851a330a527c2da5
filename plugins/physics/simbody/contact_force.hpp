#pragma once

/// @file
/// Hunt-Crossley contact between corner spheres of the robot's boxes and the ground plane z = 0,
/// all spheres in one Simbody force element.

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

/// Local linearisation of one active contact, for a linearly implicit integrator.
struct ContactJacobian {
  /// Body index of the sphere.
  SimTK::MobilizedBodyIndex body;
  /// Contact point (lowest point of the sphere) in the body frame.
  SimTK::Vec3 station;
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
  ContactMaterial material_;
  double hertz_ = 0.0;  // (4/3) k sqrt(R k)
  std::vector<BodySpheres> spheres_;
};

}  // namespace morphodev::simbody
