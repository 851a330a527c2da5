#include <cmath>
#include <cstring>
#include <random>

#include <catch2/catch.hpp>

#include "morphodev/rotation.hpp"

using morphodev::Quaternion;
using morphodev::Vec3;

namespace {

const double kPi = std::acos(-1.0);

/// The formulas the robot resolution and the ODE backend used before the SDK helpers, written
/// out again as they stood: the helpers must give these bits, not just these values.
Quaternion former_product(const Quaternion& a, const Quaternion& b) {
  return {a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
          a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
          a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
          a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0]};
}

Vec3 former_rotation(const Quaternion& q, const Vec3& v) {
  const Quaternion p{0.0, v[0], v[1], v[2]};
  const Quaternion conjugate{q[0], -q[1], -q[2], -q[3]};
  const Quaternion r = former_product(former_product(q, p), conjugate);
  return {r[1], r[2], r[3]};
}

template <typename T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(a.data(), b.data(), sizeof(a)) == 0;
}

Vec3 unit_vector(std::mt19937_64& random) {
  std::normal_distribution<double> normal;
  Vec3 v{normal(random), normal(random), normal(random)};
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}

}  // namespace

TEST_CASE("rotation: axis_angle turns the axes as the right-hand rule says") {
  const Vec3 x{1.0, 0.0, 0.0};
  const Vec3 y{0.0, 1.0, 0.0};
  const Vec3 z{0.0, 0.0, 1.0};
  const Vec3 x_about_z = morphodev::rotate(morphodev::axis_angle(z, kPi / 2), x);
  const Vec3 z_about_x = morphodev::rotate(morphodev::axis_angle(x, kPi / 2), z);
  const Vec3 x_about_y = morphodev::rotate(morphodev::axis_angle(y, kPi), x);
  for (size_t k = 0; k < 3; ++k) {
    CHECK(x_about_z[k] == Approx(y[k]).margin(1e-15));
    CHECK(z_about_x[k] == Approx(-y[k]).margin(1e-15));
    CHECK(x_about_y[k] == Approx(-x[k]).margin(1e-15));
  }
  const Quaternion q = morphodev::axis_angle(x, kPi / 3);
  CHECK(q[0] == Approx(std::cos(kPi / 6)));
  CHECK(q[1] == Approx(std::sin(kPi / 6)));
  CHECK(q[2] == 0.0);
  CHECK(q[3] == 0.0);
}

TEST_CASE("rotation: products compose rotations, the conjugate undoes one, lengths are kept") {
  std::mt19937_64 random(2020);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int i = 0; i < 200; ++i) {
    const Vec3 axis = unit_vector(random);
    const double s = angle(random);
    const double t = angle(random);
    const Quaternion a = morphodev::axis_angle(axis, s);
    const Quaternion b = morphodev::axis_angle(unit_vector(random), t);
    const Vec3 v = unit_vector(random);
    const Vec3 both = morphodev::rotate(morphodev::multiply(a, b), v);
    const Vec3 one_by_one = morphodev::rotate(a, morphodev::rotate(b, v));
    const Vec3 back = morphodev::rotate(morphodev::conjugate(a), morphodev::rotate(a, v));
    const Quaternion sum = morphodev::multiply(a, morphodev::axis_angle(axis, t));
    const Quaternion expected = morphodev::axis_angle(axis, s + t);
    double length = 0.0;
    for (size_t k = 0; k < 3; ++k) {
      CHECK(both[k] == Approx(one_by_one[k]).margin(1e-14));
      CHECK(back[k] == Approx(v[k]).margin(1e-14));
      length += both[k] * both[k];
    }
    CHECK(length == Approx(1.0).epsilon(1e-14));
    for (size_t k = 0; k < 4; ++k) CHECK(sum[k] == Approx(expected[k]).margin(1e-14));
  }
}

TEST_CASE("rotation: the helpers give the former formulas' bits on random inputs") {
  std::mt19937_64 random(15);
  std::uniform_real_distribution<double> coefficient(-1.0, 1.0);
  for (int i = 0; i < 10000; ++i) {
    const Quaternion a{coefficient(random), coefficient(random), coefficient(random),
                       coefficient(random)};
    const Quaternion b{coefficient(random), coefficient(random), coefficient(random),
                       coefficient(random)};
    const Vec3 v{coefficient(random), coefficient(random), coefficient(random)};
    REQUIRE(same_bits(morphodev::multiply(a, b), former_product(a, b)));
    REQUIRE(same_bits(morphodev::rotate(a, v), former_rotation(a, v)));
  }
}
