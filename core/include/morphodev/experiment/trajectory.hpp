#pragma once

/// @file
/// Writing the pose of every body over an evaluation as a tidy CSV.

#include <fstream>
#include <string>

#include "morphodev/experiment/evaluator.hpp"

namespace morphodev {

/// An EvaluationObserver that writes `time,body,x,y,z,qw,qx,qy,qz,sx,sy,sz` rows, one per body
/// per control step (s* are the box's full extents, so a replay can draw it).
class TrajectoryWriter final : public EvaluationObserver {
 public:
  /// Opens the file and writes the header. @throws std::runtime_error when it cannot.
  explicit TrajectoryWriter(const std::string& file);

  /// Writes the rows of one observation.
  void on_observation(const RobotInstance& robot, const Observation& observation) override;

 private:
  std::ofstream out_;
};

}  // namespace morphodev
