#pragma once

/// @file
/// What every plugin class shares, whatever its kind.

namespace morphodev {

/// The three kinds of plugin.
enum class PluginKind { kPhysics = 1, kDevelopment = 2, kFitness = 3 };

/// Lower-case name of a kind ("physics", "development", "fitness").
inline const char* to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::kPhysics:
      return "physics";
    case PluginKind::kDevelopment:
      return "development";
    case PluginKind::kFitness:
      return "fitness";
  }
  return "unknown";
}

/// Root of every plugin interface, so the loader can own any plugin object.
class PluginBase {
 public:
  virtual ~PluginBase() = default;
};

/// Maps an interface type to its kind; specialised next to each interface.
template <typename Interface>
struct PluginKindOf;

}  // namespace morphodev
