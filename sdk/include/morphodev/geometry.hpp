#pragma once

/// @file
/// Small value types shared by the robot model and the physics interface.

#include <array>

namespace morphodev {

/// A 3-vector in metres (or radians, or their rates), world frame unless stated otherwise.
using Vec3 = std::array<double, 3>;

/// A unit quaternion (w, x, y, z).
using Quaternion = std::array<double, 4>;

/// Identity rotation.
inline constexpr Quaternion kIdentityRotation{1.0, 0.0, 0.0, 0.0};

/// A rigid placement: position and orientation.
struct Pose {
  /// Position of the body's centre of mass.
  Vec3 position{0.0, 0.0, 0.0};
  /// Orientation relative to the world frame.
  Quaternion orientation = kIdentityRotation;
};

}  // namespace morphodev
