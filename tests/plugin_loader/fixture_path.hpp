#pragma once

// Where the fixture plugins of each case are built, and a helper to scan one case.

#include <filesystem>
#include <string>

#include "morphodev/plugin_registry.hpp"

namespace fixture {

/// The folder of one fixture case, e.g. folder("wrong_abi").
inline std::filesystem::path folder(const std::string& name) {
  return std::filesystem::path(MORPHODEV_FIXTURE_PLUGIN_DIR) / name;
}

/// A registry over one fixture case only.
inline morphodev::PluginRegistry discover(const std::string& name) {
  return morphodev::PluginRegistry::discover({folder(name)});
}

}  // namespace fixture
