#include "implicit_euler.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace morphodev::simbody {
namespace {

/// A copy of a Simbody matrix in Eigen form.
Eigen::MatrixXd dense(const SimTK::Matrix& m) {
  Eigen::MatrixXd out(m.nrow(), m.ncol());
  if (m.hasContiguousData()) {
    // Simbody stores a plain Matrix column by column, like Eigen.
    out = Eigen::Map<const Eigen::MatrixXd>(m.getContiguousScalarData(), m.nrow(), m.ncol());
  } else {
    for (int i = 0; i < m.nrow(); ++i)
      for (int j = 0; j < m.ncol(); ++j) out(i, j) = m(i, j);
  }
  return out;
}

}  // namespace

Eigen::VectorXd ImplicitEuler::solve_with_servos(double h) {
  // Active set: an unsaturated servo is implicit (torque k_v (target - u_new), damping k_v on
  // the diagonal); a servo whose implicit torque would exceed max_effort is held at +-max_effort.
  // udot (in rhs_) already holds the explicit torque, so each servo's rhs is corrected by
  // h (torque wanted - explicit torque).
  const std::vector<ServoChannel>& channels = model_.servos->channels();
  const size_t count = channels.size();
  saturated_.assign(count, 0);
  Eigen::VectorXd du;
  for (size_t round = 0; round <= count; ++round) {
    servo_a_ = a_;
    servo_rhs_ = rhs_;
    for (size_t c = 0; c < count; ++c) {
      const int i = servo_index_[c];
      if (saturated_[c] != 0) {
        const double limit = saturated_[c] > 0 ? channels[c].max_effort : -channels[c].max_effort;
        servo_rhs_[i] += h * (limit - servo_torque_[c]);
      } else {
        // torque(u_new) = k_v (target - u0 - du) = explicit torque - k_v du.
        const double kv = channels[c].velocity_gain;
        servo_rhs_[i] += h * (kv * (channels[c].target_speed - u0_[i]) - servo_torque_[c]);
        servo_a_(i, i) += h * kv;
      }
    }
    solver_.compute(servo_a_);
    if (solver_.info() != Eigen::Success) throw std::runtime_error("singular step matrix");
    du = solver_.solve(servo_rhs_);
    bool changed = false;
    // Servos only ever join the held set, so this ends within `count` rounds, with every free
    // servo inside its effort limit.
    for (size_t c = 0; c < count; ++c) {
      if (saturated_[c] != 0) continue;
      const int i = servo_index_[c];
      const double torque = channels[c].velocity_gain * (channels[c].target_speed - u0_[i] - du[i]);
      if (std::abs(torque) > channels[c].max_effort) {
        saturated_[c] = torque > 0 ? 1 : -1;
        changed = true;
      }
    }
    if (!changed) break;
  }
  return du;
}

void ImplicitEuler::step(SimTK::State& state, double h) {
  const SimTK::MultibodySystem& system = model_.system;
  const SimTK::SimbodyMatterSubsystem& matter = model_.matter;
  system.realize(state, SimTK::Stage::Acceleration);
  const int n = state.getNU();
  const SimTK::Vector& udot = state.getUDot();
  const SimTK::Vector& u = state.getU();
  matter.calcM(state, mass_);
  u0_.resize(n);
  udot_.resize(n);
  for (int i = 0; i < n; ++i) {
    u0_[i] = u[i];
    udot_[i] = udot[i];
  }
  a_ = dense(mass_);
  rhs_ = h * (a_ * udot_);
  // Servos, torque = clamp(k_v (target - u), +-max_effort): see solve_with_servos().
  const std::vector<ServoChannel>& channels = model_.servos->channels();
  servo_index_.resize(channels.size());
  servo_torque_.resize(channels.size());
  for (size_t c = 0; c < channels.size(); ++c) {
    const int i = channels[c].body.getFirstUIndex(state);
    servo_index_[c] = i;
    servo_torque_[c] =
        std::clamp(channels[c].velocity_gain * (channels[c].target_speed - u[i]),
                   -channels[c].max_effort, channels[c].max_effort);
  }
  // Joint limit stops: f = -k x (1 + d qdot) beyond a limit.
  for (const ModelJoint& joint : model_.joints) {
    if (joint.kind == MobilizerKind::kWeld) continue;
    const int i = joint.child.getFirstUIndex(state);
    const double q = joint.child.getOneQ(state, SimTK::MobilizerQIndex(0));
    const double x = q > joint.upper ? q - joint.upper : (q < joint.lower ? q - joint.lower : 0.0);
    if (x == 0.0) continue;
    const double d = model_.limit_dissipation;
    const double k = model_.limit_stiffness * std::max(0.0, 1.0 + (x > 0 ? d : -d) * u[i]);
    const double c = model_.limit_stiffness * std::abs(x) * d;
    a_(i, i) += h * c + h * h * k;
    rhs_[i] -= h * h * k * u[i];
  }
  // Contacts: normal stiffness and damping along world z, friction damping along x and y.
  model_.contact_model->linearize(state, contacts_);
  if (!contacts_.empty()) {
    contact_bodies_.clear();
    contact_stations_.clear();
    bool two_body = false;
    for (const ContactJacobian& c : contacts_) {
      contact_bodies_.push_back(c.body);
      contact_stations_.push_back(c.station);
      two_body = two_body || c.other != SimTK::GroundIndex;
    }
    matter.calcStationJacobian(state, contact_bodies_, contact_stations_, jacobian_);
    Eigen::MatrixXd j = dense(jacobian_);
    if (two_body) {
      // Relative velocity of the two contact points, in the (t1, t2, n) frame of each contact.
      contact_bodies_.clear();
      contact_stations_.clear();
      for (const ContactJacobian& c : contacts_) {
        contact_bodies_.push_back(c.other);
        contact_stations_.push_back(c.other_station);
      }
      matter.calcStationJacobian(state, contact_bodies_, contact_stations_, jacobian_);
      j -= dense(jacobian_);
      for (size_t c = 0; c < contacts_.size(); ++c) {
        const SimTK::UnitVec3 n(contacts_[c].normal);
        const SimTK::UnitVec3 t1 = n.perp();
        const SimTK::Vec3 t2 = n % t1;
        Eigen::Matrix3d frame;
        frame << t1[0], t1[1], t1[2], t2[0], t2[1], t2[2], n[0], n[1], n[2];
        const Eigen::Index row = 3 * static_cast<Eigen::Index>(c);
        j.middleRows(row, 3) = frame * j.middleRows(row, 3);
      }
    }
    // Weights per Jacobian row: x and y friction damping, z normal damping and stiffness.
    weights_.resize(j.rows());
    for (size_t c = 0; c < contacts_.size(); ++c) {
      const ContactJacobian& cj = contacts_[c];
      const Eigen::Index row = 3 * static_cast<Eigen::Index>(c);
      weights_[row] = weights_[row + 1] = h * cj.tangent_damping;
      weights_[row + 2] = h * cj.normal_damping + h * h * cj.normal_stiffness;
      rhs_ -= (h * h * cj.normal_stiffness * j.row(row + 2).dot(u0_)) * j.row(row + 2).transpose();
    }
    a_.noalias() += j.transpose() * weights_.asDiagonal() * j;
  }
  const Eigen::VectorXd du = solve_with_servos(h);
  u_.resize(n);
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(du[i])) throw std::runtime_error("non-finite velocity update");
    u_[i] = u0_[i] + du[i];
  }
  state.updU() = u_;
  matter.multiplyByN(state, false, u_, qdot_);
  SimTK::Vector q = state.getQ();
  q += h * qdot_;
  state.updQ() = q;
  matter.normalizeQuaternions(state);
  state.updTime() = state.getTime() + h;
}

}  // namespace morphodev::simbody
