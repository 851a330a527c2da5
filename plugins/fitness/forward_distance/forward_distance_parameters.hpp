#pragma once

/// @file
/// The typed parameters of fitness.forward_distance and their one field list (the schema, in
/// forward_distance.cpp, states names, types, ranges and defaults).

#include <nlohmann/json.hpp>

#include "morphodev/geometry.hpp"

namespace morphodev::forward_distance {

/// What value() reports.
enum class Mode { kDisplacement, kFinalCoordinate };

/// Schema names of Mode.
NLOHMANN_JSON_SERIALIZE_ENUM(Mode, {{Mode::kDisplacement, "displacement"},
                                    {Mode::kFinalCoordinate, "final_coordinate"}})

/// The parameters, typed. No defaults here: they come from the schema.
struct ForwardDistanceParameters {
  /// Direction of travel, as given (not yet normalised).
  morphodev::Vec3 axis{};
  /// What value() reports.
  Mode mode{};
};

/// Visits every field with its key (the one field list).
template <typename Visitor>
void for_each_field(ForwardDistanceParameters& p, Visitor&& visit) {
  visit("axis", p.axis);
  visit("mode", p.mode);
}

}  // namespace morphodev::forward_distance
