#include "morphodev/experiment/trajectory.hpp"

#include <stdexcept>

#include "morphodev/io/number_text.hpp"


namespace morphodev {

TrajectoryWriter::TrajectoryWriter(const std::string& file) : out_(file) {
  if (!out_) throw std::runtime_error("cannot write trajectory file " + file);
  out_ << "time,body,x,y,z,qw,qx,qy,qz,sx,sy,sz\n";
}

void TrajectoryWriter::on_observation(const RobotInstance& robot, const Observation& observation) {
  for (size_t b = 0; b < robot.bodies.size() && b < observation.bodies.size(); ++b) {
    const Pose& pose = observation.bodies[b].pose;
    const Vec3& size = robot.bodies[b].size;
    out_ << format_double(observation.time) << ',' << robot.bodies[b].name;
    for (double v : pose.position) out_ << ',' << format_double(v);
    for (double v : pose.orientation) out_ << ',' << format_double(v);
    for (double v : size) out_ << ',' << format_double(v);
    out_ << '\n';
  }
}

}  // namespace morphodev
