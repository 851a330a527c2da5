// Measures physics.simbody on the conformance suite's hand-built quadruped: settled height and
// cost per 3 s evaluation (30 control steps of 100 ms, 20 physics steps of 5 ms each).
// Usage: simbody_driver [extension] [evaluations] [params-json]
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include <nlohmann/json.hpp>

#include "robot_fixtures.hpp"
#include "simbody_backend.hpp"

int main(int argc, char** argv) {
  using namespace morphodev;
  const double extension = argc > 1 ? std::atof(argv[1]) : 0.0;
  const int evaluations = argc > 2 ? std::atoi(argv[2]) : 10;
  const nlohmann::json params =
      argc > 3 ? nlohmann::json::parse(argv[3]) : nlohmann::json::object();
  const simbody::SimbodyBackend backend(params);
  const RobotInstance robot = conformance::quadruped(extension);
  const PhysicsSettings settings;
  double height = 0.0, x = 0.0;
  bool sane = true;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  for (int e = 0; e < evaluations; ++e) {
    auto sim = backend.create(robot, settings);
    for (int k = 0; k < 30; ++k) {
      std::vector<double> targets(robot.controlled.size());
      // Evaluation 0 stands still; the others move every joint with a sine.
      for (size_t i = 0; i < targets.size(); ++i) {
        targets[i] = e == 0 ? 0.0 : 0.8 * std::sin(1.0 * k + static_cast<double>(i) * e);
      }
      sim->set_targets(targets);
      for (int s = 0; s < 20; ++s) sim->step();
    }
    const Observation& obs = sim->observe();
    if (e == 0) height = obs.bodies[0].pose.position[2];
    x += obs.bodies[0].pose.position[0];
    sane = sane && obs.sane;
  }
  const double cpu = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "extension %.4f  settled torso z %.5f m (expected %.5f)  cpu ms/evaluation %.2f  wall "
      "ms/evaluation "
      "%.2f  sane %d  mean x %.4f\n",
      extension, height, 0.100 + extension, 1000.0 * cpu / evaluations,
      1000.0 * seconds / evaluations, sane ? 1 : 0, x / evaluations);
  return 0;
}
