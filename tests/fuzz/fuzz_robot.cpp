// Robot files: the check, then the model and its resolved instance at the defaults.
#include "fuzz_support.hpp"
#include "morphodev/robot_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace morphodev;
  const auto document = fuzz::parse(data, size, "fuzz_robot.json");
  if (!document) return 0;
  if (!RobotModel::check(*document, "fuzz_robot.json").empty()) return 0;
  try {
    const RobotModel robot = RobotModel::from_json(*document, "fuzz_robot.json");
    robot.resolve({});
  } catch (const InputError&) {
  }
  return 0;
}
