#pragma once

/// @file
/// A linear schedule over generations, shared by development strategies that move one
/// morphology parameter from a start value to an end value (development.growth,
/// development.motion_range).

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "morphodev/development.hpp"

namespace morphodev {

/// A value that goes linearly from start (generation 0) to end (generation `generations`), then
/// stays at end: value(g) = start + (end - start) * min(g / generations, 1). With generations
/// == 0 the value is end from the start.
struct LinearSchedule {
  /// Value at generation 0.
  double start = 0.0;
  /// Value from generation `generations` on.
  double end = 0.0;
  /// Generation at which end is reached; >= 0.
  int generations = 0;

  /// The value at a generation; generations before 0 count as 0.
  double at(int generation) const {
    if (generations <= 0) return end;
    const double fraction =
        std::min(static_cast<double>(std::max(generation, 0)) / generations, 1.0);
    return start + (end - start) * fraction;
  }
};

/// Reads "start", "end" and "generations" from a plugin's parameters, each optional (the given
/// defaults fill what is missing).
/// @throws std::invalid_argument naming the JSON pointer when a value has the wrong type, is
/// not finite, or generations is negative.
inline LinearSchedule read_linear_schedule(const nlohmann::json& params,
                                           const LinearSchedule& defaults) {
  if (!params.is_object()) throw std::invalid_argument("/: expected an object of parameters");
  LinearSchedule schedule = defaults;
  const auto read_number = [&params](const char* key, double& value) {
    const auto it = params.find(key);
    if (it == params.end()) return;
    if (!it->is_number() || !std::isfinite(it->get<double>())) {
      throw std::invalid_argument(std::string("/") + key + ": expected a finite number");
    }
    value = it->get<double>();
  };
  read_number("start", schedule.start);
  read_number("end", schedule.end);
  const auto it = params.find("generations");
  if (it != params.end()) {
    const double n = it->is_number() ? it->get<double>() : -1.0;
    if (!(n >= 0.0 && n <= 1e9 && std::floor(n) == n)) {
      throw std::invalid_argument("/generations: expected an integer >= 0");
    }
    schedule.generations = static_cast<int>(n);
  }
  return schedule;
}

/// Reads the name of the morphology parameter a schedule drives ("parameter"), or the default.
/// @throws std::invalid_argument when it is present but not a non-empty string.
inline std::string read_parameter_name(const nlohmann::json& params, const std::string& fallback) {
  const auto it = params.find("parameter");
  if (it == params.end()) return fallback;
  if (!it->is_string() || it->get<std::string>().empty()) {
    throw std::invalid_argument(
        "/parameter: expected the non-empty name of a morphology parameter");
  }
  return it->get<std::string>();
}

/// A development strategy that drives one named morphology parameter along a LinearSchedule,
/// read from the plugin parameters "parameter", "start", "end" and "generations". A plugin
/// derives from it and passes its own defaults.
class LinearDevelopment : public DevelopmentStrategy {
 public:
  /// Reads the parameters; missing ones take the given defaults.
  /// @throws std::invalid_argument naming the JSON pointer of a bad value.
  LinearDevelopment(const nlohmann::json& params, const std::string& default_parameter,
                    const LinearSchedule& default_schedule)
      : parameter_(read_parameter_name(params, default_parameter)),
        schedule_(read_linear_schedule(params, default_schedule)) {}

  /// {parameter: schedule(generation)}.
  MorphologyParameters at(const DevelopmentClock& clock) const override {
    return {{parameter_, schedule_.at(clock.generation)}};
  }

 private:
  std::string parameter_;
  LinearSchedule schedule_;
};

}  // namespace morphodev
