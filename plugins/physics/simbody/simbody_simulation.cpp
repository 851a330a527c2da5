#include "simbody_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

namespace morphodev::simbody {
namespace {

constexpr double kMaxLinearSpeed = 50.0;    // m/s
constexpr double kMaxAngularSpeed = 500.0;  // rad/s
constexpr double kMinHeight = -0.05;        // m, centre of mass below the ground plane

std::unique_ptr<SimTK::Integrator> make_integrator(const SimTK::MultibodySystem& system,
                                                   const SimbodyParameters& p, double step) {
  const double h = step / p.substeps;
  std::unique_ptr<SimTK::Integrator> integ;
  switch (p.integrator) {
    case IntegratorKind::kLinearlyImplicitEuler:
      return nullptr;
    case IntegratorKind::kSemiExplicitEuler:
      integ = std::make_unique<SimTK::SemiExplicitEulerIntegrator>(system, h);
      break;
    case IntegratorKind::kSemiExplicitEuler2:
      integ = std::make_unique<SimTK::SemiExplicitEuler2Integrator>(system);
      break;
    case IntegratorKind::kRungeKutta2:
      integ = std::make_unique<SimTK::RungeKutta2Integrator>(system);
      break;
    case IntegratorKind::kRungeKutta3:
      integ = std::make_unique<SimTK::RungeKutta3Integrator>(system);
      break;
    case IntegratorKind::kRungeKuttaMerson:
      integ = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
      break;
    case IntegratorKind::kVerlet:
      integ = std::make_unique<SimTK::VerletIntegrator>(system);
      break;
    case IntegratorKind::kExplicitEuler:
      integ = std::make_unique<SimTK::ExplicitEulerIntegrator>(system);
      break;
  }
  integ->setAccuracy(p.accuracy);
  integ->setAllowInterpolation(false);
  integ->setReturnEveryInternalStep(false);
  if (p.error_control) {
    integ->setMaximumStepSize(step);
  } else {
    integ->setFixedStepSize(h);
  }
  return integ;
}

bool finite(const Vec3& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

double norm(const Vec3& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

bool sane(const BodyState& b) {
  const Quaternion& q = b.pose.orientation;
  if (!finite(b.pose.position) || !finite(b.linear_velocity) || !finite(b.angular_velocity) ||
      !std::isfinite(q[0]) || !std::isfinite(q[1]) || !std::isfinite(q[2]) ||
      !std::isfinite(q[3])) {
    return false;
  }
  return norm(b.linear_velocity) <= kMaxLinearSpeed &&
         norm(b.angular_velocity) <= kMaxAngularSpeed && b.pose.position[2] >= kMinHeight;
}

}  // namespace

SimbodySimulation::SimbodySimulation(const RobotInstance& robot, const PhysicsSettings& settings,
                                     const SimbodyParameters& params)
    : robot_(robot), settings_(settings), params_(params) {
  if (!(settings.step > 0.0) || !std::isfinite(settings.step)) {
    throw std::invalid_argument("physics step must be a positive number of seconds");
  }
  if (!std::isfinite(settings.gravity)) throw std::invalid_argument("gravity must be finite");
  for (const TargetRange& range : robot.controlled) {
    if (range.joint < 0 || range.joint >= static_cast<int>(robot.joints.size())) {
      throw std::invalid_argument("controlled joint index " + std::to_string(range.joint) +
                                  " is not a joint of the robot");
    }
  }
  model_ = build_model(robot_, settings_, params_);
  targets_.assign(robot_.joints.size(), 0.0);
  if (params_.integrator == IntegratorKind::kLinearlyImplicitEuler) {
    implicit_ = std::make_unique<ImplicitEuler>(*model_);
    state_ = model_->system.getDefaultState();
    set_start_state(*model_, robot_, state_);
  } else {
    integrator_ = make_integrator(model_->system, params_, settings_.step);
    SimTK::State start = model_->system.getDefaultState();
    set_start_state(*model_, robot_, start);
    integrator_->initialize(start);
  }
  observation_.bodies.resize(robot_.bodies.size());
  observation_.joint_positions.resize(robot_.joints.size());
  update_observation();
}

void SimbodySimulation::set_targets(const std::vector<double>& targets) {
  if (targets.size() != robot_.controlled.size()) {
    throw std::invalid_argument("expected " + std::to_string(robot_.controlled.size()) +
                                " joint targets, got " + std::to_string(targets.size()));
  }
  for (size_t i = 0; i < targets.size(); ++i) {
    targets_[static_cast<size_t>(robot_.controlled[i].joint)] = targets[i];
  }
}

void SimbodySimulation::update_servo_speeds() {
  const SimTK::State& state = this->state();
  for (size_t j = 0; j < robot_.joints.size(); ++j) {
    const ModelJoint& mj = model_->joints[j];
    if (mj.servo < 0) continue;
    const ServoInstance& servo = robot_.joints[j].servo;
    const double position = mj.child.getOneQ(state, SimTK::MobilizerQIndex(0));
    double error = targets_[j] - position;
    if (robot_.joints[j].cyclic) {  // the shorter way round
      error -= 2.0 * SimTK::Pi * std::floor((error + SimTK::Pi) / (2.0 * SimTK::Pi));
    }
    const double speed = std::clamp(servo.gain * error, -servo.max_speed, servo.max_speed);
    model_->servos->set_target_speed(mj.servo, speed);
  }
  // The servo torques are Dynamics-stage results the integrator may have cached.
  if (implicit_) {
    state_.invalidateAllCacheAtOrAbove(SimTK::Stage::Dynamics);
  } else {
    integrator_->reinitialize(SimTK::Stage::Dynamics, false);
  }
}

void SimbodySimulation::step() {
  const long long next = steps_ + 1;
  if (!observation_.sane) {
    // A broken simulation only lets time pass.
    steps_ = next;
    observation_.time = static_cast<double>(steps_) * settings_.step;
    return;
  }
  try {
    update_servo_speeds();
    if (implicit_) {
      const double h = settings_.step / params_.substeps;
      for (int i = 0; i < params_.substeps; ++i) implicit_->step(state_, h);
      state_.updTime() = static_cast<double>(next) * settings_.step;
    } else {
      advance(static_cast<double>(next) * settings_.step);
    }
  } catch (const std::exception&) {
    steps_ = next;
    observation_.time = static_cast<double>(steps_) * settings_.step;
    observation_.sane = false;
    return;
  }
  steps_ = next;
  update_observation();
}

void SimbodySimulation::advance(double end) {
  {
    // After reinitialize() the integrator first reports the start of a continuous interval
    // without moving, so call until the step's end time is reached.
    for (int call = 0; call < 8 && integrator_->getTime() < end; ++call) {
      integrator_->stepTo(end);
    }
    if (integrator_->getTime() < end) throw std::runtime_error("integrator did not advance");
  }
}

void SimbodySimulation::update_observation() {
  const SimTK::State& state = this->state();
  model_->system.realize(state, SimTK::Stage::Velocity);
  observation_.time = static_cast<double>(steps_) * settings_.step;
  bool ok = true;
  for (size_t b = 0; b < robot_.bodies.size(); ++b) {
    const SimTK::MobilizedBody& mobod = model_->bodies[b];
    const SimTK::Transform& host = mobod.getBodyTransform(state);
    const SimTK::Transform x = host * model_->offsets[b];
    SimTK::SpatialVec v = mobod.getBodyVelocity(state);
    v[1] += v[0] % (host.R() * model_->offsets[b].p());
    const SimTK::Quaternion q = x.R().convertRotationToQuaternion();
    BodyState& out = observation_.bodies[b];
    out.pose.position = {x.p()[0], x.p()[1], x.p()[2]};
    out.pose.orientation = {q[0], q[1], q[2], q[3]};
    out.angular_velocity = {v[0][0], v[0][1], v[0][2]};
    out.linear_velocity = {v[1][0], v[1][1], v[1][2]};
    ok = ok && sane(out);
  }
  for (size_t j = 0; j < robot_.joints.size(); ++j) {
    const ModelJoint& mj = model_->joints[j];
    observation_.joint_positions[j] =
        mj.kind == MobilizerKind::kWeld ? 0.0 : mj.child.getOneQ(state, SimTK::MobilizerQIndex(0));
    ok = ok && std::isfinite(observation_.joint_positions[j]);
  }
  observation_.sane = ok;
}

}  // namespace morphodev::simbody
