#pragma once

/// @file
/// A linear schedule over generations, shared by development strategies that move one
/// morphology parameter from a start value to an end value (development.growth,
/// development.motion_range).

#include <algorithm>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

#include "morphodev/development.hpp"
#include "morphodev/plugin_parameters.hpp"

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

/// The parameters of a LinearDevelopment plugin: the morphology parameter it drives and its
/// schedule. No defaults here: each plugin's schema states them and the registry fills them in.
struct LinearDevelopmentParameters {
  /// Name of the morphology parameter ("parameter").
  std::string parameter;
  /// Its schedule ("start", "end", "generations").
  LinearSchedule schedule;
};

/// Visits every field with its key (the one field list of LinearDevelopmentParameters).
template <typename Visitor>
void for_each_field(LinearDevelopmentParameters& p, Visitor&& visit) {
  visit("parameter", p.parameter);
  visit("start", p.schedule.start);
  visit("end", p.schedule.end);
  visit("generations", p.schedule.generations);
}

/// What a LinearDevelopment plugin's schema says of itself: its title, the defaults of
/// "parameter", "start" and "end", and what they mean for it.
struct LinearDevelopmentDefaults {
  /// The schema's title, e.g. "development.growth parameters".
  const char* title;
  /// Default morphology parameter name.
  const char* parameter;
  /// What that parameter is.
  const char* parameter_description;
  /// Default value at generation 0.
  double start;
  /// What the start value means.
  const char* start_description;
  /// Default value from generation N on.
  double end;
};

/// The parameters schema (JSON Schema draft 7 text) of a LinearDevelopment plugin: the four keys
/// of its field list with their one statement of types and ranges ("parameter" a non-empty
/// string, "start" and "end" numbers, "generations" an integer 0 to 1e9, default 60), no other
/// keys, and the plugin's defaults and descriptions.
inline std::string linear_development_schema(const LinearDevelopmentDefaults& d) {
  using nlohmann::ordered_json;
  ordered_json properties;
  properties["parameter"] = {{"type", "string"},
                             {"minLength", 1},
                             {"default", d.parameter},
                             {"description", d.parameter_description}};
  properties["start"] = {
      {"type", "number"}, {"default", d.start}, {"description", d.start_description}};
  properties["end"] = {{"type", "number"},
                       {"default", d.end},
                       {"description", "Value reached at generation N and kept after"}};
  properties["generations"] = {
      {"type", "integer"},
      {"minimum", 0},
      {"maximum", 1000000000},
      {"default", 60},
      {"description",
       "N, the generation at which the end value is reached (0: end from the start)"}};
  return ordered_json{{"$schema", "http://json-schema.org/draft-07/schema#"},
                      {"title", d.title},
                      {"type", "object"},
                      {"additionalProperties", false},
                      {"properties", properties}}
      .dump(2);
}

/// A development strategy that drives one named morphology parameter along a LinearSchedule,
/// read from the plugin parameters "parameter", "start", "end" and "generations". A plugin
/// derives from it; its schema states the names' types, ranges and defaults.
class LinearDevelopment : public DevelopmentStrategy {
 public:
  /// Reads parameters the registry validated and completed with the schema's defaults.
  /// @throws nlohmann::json::exception when a key is missing or has another type.
  explicit LinearDevelopment(const nlohmann::json& resolved) {
    LinearDevelopmentParameters p;
    read_fields(resolved, p);
    parameter_ = std::move(p.parameter);
    schedule_ = p.schedule;
  }

  /// {parameter: schedule(generation)}.
  MorphologyParameters at(const DevelopmentClock& clock) const override {
    return {{parameter_, schedule_.at(clock.generation)}};
  }

 private:
  std::string parameter_;
  LinearSchedule schedule_;
};

}  // namespace morphodev
