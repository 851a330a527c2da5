#include "servo_force.hpp"

#include <algorithm>

namespace morphodev::simbody {

int ServoForce::add_channel(const SimTK::MobilizedBody& body, double max_effort,
                            double velocity_gain) {
  channels_.push_back(ServoChannel{body, max_effort, velocity_gain, 0.0});
  return static_cast<int>(channels_.size()) - 1;
}

void ServoForce::calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>&,
                           SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const {
  for (const ServoChannel& channel : channels_) {
    const double speed = channel.body.getOneU(state, SimTK::MobilizerUIndex(0));
    const double effort = std::clamp(channel.velocity_gain * (channel.target_speed - speed),
                                     -channel.max_effort, channel.max_effort);
    channel.body.applyOneMobilityForce(state, SimTK::MobilizerUIndex(0), effort, mobility_forces);
  }
}

}  // namespace morphodev::simbody
