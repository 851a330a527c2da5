#include "simbody_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>
#include <string>

namespace morphodev::simbody {
namespace {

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

}  // namespace

SimbodySimulation::SimbodySimulation(const RobotInstance& robot, const PhysicsSettings& settings,
                                     const SimbodyParameters& params)
    : Simulation(robot, settings), robot_(robot), settings_(settings), params_(params) {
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
  start();
}

void SimbodySimulation::do_set_targets(const std::vector<double>& targets) {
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

bool SimbodySimulation::do_step() {
  const long long next = steps_ + 1;
  steps_ = next;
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
    return false;
  }
  return true;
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

void SimbodySimulation::do_observe(Observation& observation) {
  const SimTK::State& state = this->state();
  model_->system.realize(state, SimTK::Stage::Velocity);
  for (size_t b = 0; b < robot_.bodies.size(); ++b) {
    const SimTK::MobilizedBody& mobod = model_->bodies[b];
    const SimTK::Transform& host = mobod.getBodyTransform(state);
    const SimTK::Transform x = host * model_->offsets[b];
    SimTK::SpatialVec v = mobod.getBodyVelocity(state);
    v[1] += v[0] % (host.R() * model_->offsets[b].p());
    const SimTK::Quaternion q = x.R().convertRotationToQuaternion();
    BodyState& out = observation.bodies[b];
    out.pose.position = {x.p()[0], x.p()[1], x.p()[2]};
    out.pose.orientation = {q[0], q[1], q[2], q[3]};
    out.angular_velocity = {v[0][0], v[0][1], v[0][2]};
    out.linear_velocity = {v[1][0], v[1][1], v[1][2]};
  }
  for (size_t j = 0; j < robot_.joints.size(); ++j) {
    const ModelJoint& mj = model_->joints[j];
    observation.joint_positions[j] =
        mj.kind == MobilizerKind::kWeld ? 0.0 : mj.child.getOneQ(state, SimTK::MobilizerQIndex(0));
  }
}

}  // namespace morphodev::simbody
