#pragma once

/// @file
/// Helpers shared by the validation tests.

#include <filesystem>

#include "morphodev/plugin_registry.hpp"

namespace validation_test {

/// The plugins of this build.
inline const morphodev::PluginRegistry& plugins() {
  static const morphodev::PluginRegistry registry = morphodev::PluginRegistry::discover(
      {std::filesystem::path(MORPHODEV_BINARY_DIR) / "plugins"});
  return registry;
}

/// tests/validation/invalid.
inline std::filesystem::path corpus() {
  return std::filesystem::path(MORPHODEV_SOURCE_DIR) / "tests" / "validation" / "invalid";
}

/// tests/validation/valid.
inline std::filesystem::path valid() {
  return std::filesystem::path(MORPHODEV_SOURCE_DIR) / "tests" / "validation" / "valid";
}

}  // namespace validation_test
