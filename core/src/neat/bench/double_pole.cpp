#include <algorithm>
#include <cmath>

#include "morphodev/neat/benchmarks.hpp"

namespace morphodev::neat::bench {
namespace {

constexpr double kGravity = -9.8;
constexpr double kMassCart = 1.0;
constexpr double kMassPole1 = 0.1;
constexpr double kHalfLength1 = 0.5;  // the long pole is 1 m
constexpr double kMassPole2 = 0.01;
constexpr double kHalfLength2 = 0.05;  // the short pole is 0.1 m
constexpr double kPoleFriction = 0.000002;
constexpr double kForceMagnitude = 10.0;
constexpr double kTau = 0.01;
constexpr double kTrackLimit = 2.4;
constexpr double kPoleLimit = 36.0 * 3.14159265358979323846 / 180.0;

}  // namespace

DoublePole::State DoublePole::standard_start() {
  return start_at(gruau_setup().start_angle);
}

DoublePole::State DoublePole::start_at(double angle) {
  return {0.0, 0.0, angle, 0.0, 0.0, 0.0};
}

PoleSetup gruau_setup() {
  return PoleSetup{};
}

PoleSetup neat_code_setup() {
  PoleSetup s;
  s.bias_input = 0.5;
  s.start_angle = 0.07;
  return s;
}

DoublePole::DoublePole(const State& state) : state_(state) {}

DoublePole::State DoublePole::derivatives(double force, const State& s) const {
  const double cos1 = std::cos(s[2]), sin1 = std::sin(s[2]);
  const double cos2 = std::cos(s[4]), sin2 = std::sin(s[4]);
  const double ml1 = kHalfLength1 * kMassPole1;
  const double ml2 = kHalfLength2 * kMassPole2;
  const double friction1 = kPoleFriction * s[3] / ml1;
  const double friction2 = kPoleFriction * s[5] / ml2;
  // Effective force and mass of each pole on the cart.
  const double f1 =
      ml1 * s[3] * s[3] * sin1 + 0.75 * kMassPole1 * cos1 * (friction1 + kGravity * sin1);
  const double f2 =
      ml2 * s[5] * s[5] * sin2 + 0.75 * kMassPole2 * cos2 * (friction2 + kGravity * sin2);
  const double m1 = kMassPole1 * (1.0 - 0.75 * cos1 * cos1);
  const double m2 = kMassPole2 * (1.0 - 0.75 * cos2 * cos2);
  const double xacc = (force + f1 + f2) / (m1 + m2 + kMassCart);
  const double acc1 = -0.75 * (xacc * cos1 + kGravity * sin1 + friction1) / kHalfLength1;
  const double acc2 = -0.75 * (xacc * cos2 + kGravity * sin2 + friction2) / kHalfLength2;
  return {s[1], xacc, s[3], acc1, s[5], acc2};
}

void DoublePole::step(double action) {
  const double force = (std::clamp(action, 0.0, 1.0) - 0.5) * kForceMagnitude * 2.0;
  for (int k = 0; k < 2; ++k) {
    const State& s = state_;
    auto add = [](const State& a, const State& d, double h) {
      State r;
      for (std::size_t i = 0; i < r.size(); ++i) r[i] = a[i] + h * d[i];
      return r;
    };
    const State k1 = derivatives(force, s);
    const State k2 = derivatives(force, add(s, k1, kTau / 2));
    const State k3 = derivatives(force, add(s, k2, kTau / 2));
    const State k4 = derivatives(force, add(s, k3, kTau));
    State next;
    for (std::size_t i = 0; i < next.size(); ++i) {
      next[i] = s[i] + kTau / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    }
    state_ = next;
  }
}

bool DoublePole::failed() const {
  return std::fabs(state_[0]) > kTrackLimit || std::fabs(state_[2]) > kPoleLimit ||
         std::fabs(state_[4]) > kPoleLimit;
}

}  // namespace morphodev::neat::bench
