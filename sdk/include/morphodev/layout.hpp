#pragma once

/// @file
/// The layout record of the plugin ABI handshake. Each side of the plugin boundary, the core and
/// every plugin, computes the sizes and alignments of the types that cross the boundary with its
/// own compiler and its own copy of these headers, and names its standard library. The loader
/// compares a plugin's record with its own before it calls anything else in the plugin, so a
/// plugin built with other headers, other compiler flags or another standard library is
/// refused by name instead of crashing. The list below is part of the ABI (kAbiVersion).

#include <cstddef>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "morphodev/development.hpp"
#include "morphodev/errors.hpp"
#include "morphodev/fitness.hpp"
#include "morphodev/geometry.hpp"
#include "morphodev/physics.hpp"
#include "morphodev/plugin_base.hpp"
#include "morphodev/reference_loop.hpp"
#include "morphodev/robot_instance.hpp"

namespace morphodev {

/// Size and alignment of one type that crosses the plugin boundary. Plain C layout.
struct LayoutEntry {
  /// The type as spelled in the SDK, for example "morphodev::Simulation".
  const char* type;
  /// sizeof(type).
  std::size_t size;
  /// alignof(type).
  std::size_t alignment;
};

/// One side's layout record. Plain C layout: the loader reads it only after the ABI versions
/// matched.
struct LayoutRecord {
  /// The C++ standard library and its ABI, for example "libstdc++ (C++11 ABI)".
  const char* standard_library;
  /// Number of entries.
  std::size_t count;
  /// The boundary types, in the order of the SDK's list.
  const LayoutEntry* entries;
};

/// Signature of the exported layout record accessor.
using PluginLayoutFunction = const LayoutRecord*();
/// Name of the exported layout record accessor, called right after the ABI probe.
inline constexpr const char* kLayoutSymbol = "morphodev_plugin_layout";

/// The standard library this translation unit is compiled against, with the settings that
/// change its layouts.
inline constexpr const char* kStandardLibrary =
#if defined(_LIBCPP_VERSION)
    "libc++"
#elif defined(__GLIBCXX__) && _GLIBCXX_USE_CXX11_ABI
    "libstdc++ (C++11 ABI)"
#elif defined(__GLIBCXX__)
    "libstdc++ (pre-C++11 ABI)"
#else
    "unknown standard library"
#endif
#if defined(_GLIBCXX_DEBUG) || defined(_LIBCPP_DEBUG)
    ", debug mode"
#endif
    ;

namespace detail {

/// A LayoutEntry for the type T, named as written.
#define MORPHODEV_LAYOUT_ENTRY(...) \
  { #__VA_ARGS__, sizeof(__VA_ARGS__), alignof(__VA_ARGS__) }

/// Every type passed across the boundary, by value, reference or pointer, or derived from there.
inline constexpr LayoutEntry kLayoutEntries[] = {
    MORPHODEV_LAYOUT_ENTRY(morphodev::PluginBase),
    MORPHODEV_LAYOUT_ENTRY(morphodev::PhysicsBackend),
    MORPHODEV_LAYOUT_ENTRY(morphodev::Simulation),
    MORPHODEV_LAYOUT_ENTRY(std::unique_ptr<morphodev::Simulation>),
    MORPHODEV_LAYOUT_ENTRY(morphodev::PhysicsSettings),
    MORPHODEV_LAYOUT_ENTRY(morphodev::Observation),
    MORPHODEV_LAYOUT_ENTRY(morphodev::BodyState),
    MORPHODEV_LAYOUT_ENTRY(morphodev::Pose),
    MORPHODEV_LAYOUT_ENTRY(morphodev::RobotInstance),
    MORPHODEV_LAYOUT_ENTRY(morphodev::BodyInstance),
    MORPHODEV_LAYOUT_ENTRY(morphodev::JointInstance),
    MORPHODEV_LAYOUT_ENTRY(morphodev::ServoInstance),
    MORPHODEV_LAYOUT_ENTRY(morphodev::BodyPoint),
    MORPHODEV_LAYOUT_ENTRY(morphodev::TargetRange),
    MORPHODEV_LAYOUT_ENTRY(morphodev::DevelopmentStrategy),
    MORPHODEV_LAYOUT_ENTRY(morphodev::DevelopmentClock),
    MORPHODEV_LAYOUT_ENTRY(morphodev::MorphologyParameters),
    MORPHODEV_LAYOUT_ENTRY(morphodev::FitnessFunction),
    MORPHODEV_LAYOUT_ENTRY(morphodev::ReferenceLoop),
    MORPHODEV_LAYOUT_ENTRY(morphodev::ReferenceRun),
    MORPHODEV_LAYOUT_ENTRY(morphodev::Problem),
    MORPHODEV_LAYOUT_ENTRY(morphodev::InputError),
    MORPHODEV_LAYOUT_ENTRY(morphodev::PluginError),
    MORPHODEV_LAYOUT_ENTRY(std::string),
    MORPHODEV_LAYOUT_ENTRY(std::vector<double>),
};

#undef MORPHODEV_LAYOUT_ENTRY

}  // namespace detail

/// This side's layout record: what a plugin exports, and what the loader compares it with.
inline const LayoutRecord& layout_record() {
  static constexpr LayoutRecord record{kStandardLibrary, std::size(detail::kLayoutEntries),
                                       detail::kLayoutEntries};
  return record;
}

}  // namespace morphodev
