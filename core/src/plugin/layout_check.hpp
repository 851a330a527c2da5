#pragma once

/// @file
/// The loader's half of the layout handshake: a plugin's layout record against the core's.

#include <string>

#include "morphodev/layout.hpp"

namespace morphodev {

/// What differs between a plugin's layout record and this morphodev's (standard library, and
/// each boundary type whose size or alignment differs, with both values), or "" when nothing
/// does.
std::string layout_problem(const LayoutRecord& plugin, const LayoutRecord& core = layout_record());

}  // namespace morphodev
