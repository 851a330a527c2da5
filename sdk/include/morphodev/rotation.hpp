#pragma once

/// @file
/// Quaternion helpers on the SDK's value types: the one copy used by the core's robot resolution
/// and by the physics backends.
///
/// These are written out by hand, not taken from Eigen: Eigen's quaternion product sums the
/// terms in another order (and has SIMD versions), and its vector rotation uses another formula,
/// so both differ from these in the last bit for most inputs. The robot's poses, and so every
/// published result, were computed with these formulas; tests/robot/rotation_test.cpp holds them
/// to it.

#include <cmath>

#include "morphodev/geometry.hpp"

namespace morphodev {

/// Hamilton product a * b (first b, then a), summed in the order written here.
inline Quaternion multiply(const Quaternion& a, const Quaternion& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

/// Conjugate: the inverse of a unit quaternion.
inline Quaternion conjugate(const Quaternion& q) {
  return {q[0], -q[1], -q[2], -q[3]};
}

/// Rotation by `angle` radians about the unit vector `axis` (right-handed).
inline Quaternion axis_angle(const Vec3& axis, double angle) {
  const double s = std::sin(angle / 2.0);
  return {std::cos(angle / 2.0), axis[0] * s, axis[1] * s, axis[2] * s};
}

/// v rotated by the unit quaternion q, as the vector part of q (0, v) q*.
inline Vec3 rotate(const Quaternion& q, const Vec3& v) {
  const Quaternion r = multiply(multiply(q, {0.0, v[0], v[1], v[2]}), conjugate(q));
  return {r[1], r[2], r[3]};
}

}  // namespace morphodev
