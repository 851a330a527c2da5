#pragma once

/// @file
/// The typed parameters of development.none and their one field list (the schema, in none.cpp,
/// states names, types and defaults).

#include "morphodev/development.hpp"

namespace morphodev::none {

/// The parameters, typed. No defaults here: they come from the schema.
struct NoneParameters {
  /// Pinned morphology parameters (name -> value).
  morphodev::MorphologyParameters values;
};

/// Visits every field with its key (the one field list).
template <typename Visitor>
void for_each_field(NoneParameters& p, Visitor&& visit) {
  visit("values", p.values);
}

}  // namespace morphodev::none
