#pragma once

/// @file
/// Discovery, checking and loading of plugin libraries (Boost.DLL).

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "morphodev/errors.hpp"
#include "morphodev/plugin_base.hpp"

namespace morphodev {

/// What the registry knows of one accepted plugin.
struct PluginInfo {
  /// Dotted name, "physics.ode".
  std::string name;
  /// Kind, matching the name's first part.
  PluginKind kind = PluginKind::kPhysics;
  /// The plugin's own version.
  std::string version;
  /// One-line description.
  std::string description;
  /// The library file it came from.
  std::filesystem::path library;
  /// JSON Schema of its parameters.
  nlohmann::json parameters_schema;
};

/// A library on the search path that was refused, and why.
struct PluginRefusal {
  /// The library file.
  std::filesystem::path library;
  /// Why it was refused.
  std::string reason;
};

/// The folders searched for plugins, in order: each entry of MORPHODEV_PLUGIN_PATH
/// (colon-separated), the build's plugin folder, the install's plugin folder, and
/// <program folder>/../lib/morphodev/plugins. Folders that do not exist are skipped.
std::vector<std::filesystem::path> default_plugin_search_path();

/// The plugins found on a search path. Libraries stay loaded while the registry or any object
/// created from them lives.
class PluginRegistry {
 public:
  /// Scans every folder (not recursively) for shared libraries and checks each one: the ABI
  /// version first, then the descriptor (name, kind, version, parameter schema). A library
  /// that fails a check is recorded in refusals() and never called again. When two libraries
  /// declare the same name, the first one on the path wins and the other is refused.
  static PluginRegistry discover(const std::vector<std::filesystem::path>& search_path);

  /// discover(default_plugin_search_path()), computed once per process.
  static const PluginRegistry& instance();

  /// Checks one library file; throws PluginError naming the file and the reason.
  static PluginInfo inspect(const std::filesystem::path& library);

  /// The accepted plugins, sorted by name.
  const std::vector<PluginInfo>& plugins() const { return plugins_; }
  /// The refused libraries, in the order found.
  const std::vector<PluginRefusal>& refusals() const { return refusals_; }
  /// The folders searched.
  const std::vector<std::filesystem::path>& search_path() const { return search_path_; }

  /// The plugin of that name, or nullptr.
  const PluginInfo* find(const std::string& name) const;
  /// Sorted names of the plugins of one kind.
  std::vector<std::string> names(PluginKind kind) const;

  /// Checks a plugin choice: the name exists and is of that kind, the parameters satisfy the
  /// plugin's schema. Returns the parameters with the schema's top-level defaults filled in.
  /// @throws InputError naming file and pointer (pointer is where the choice sits, for example
  /// "/physics"), listing the valid names for an unknown one.
  nlohmann::json resolve_parameters(PluginKind kind, const std::string& name,
                                    const nlohmann::json& parameters, const std::string& file,
                                    const std::string& pointer) const;

  /// Creates a plugin object. The parameters are validated against the plugin's schema and
  /// completed with its defaults (resolve_parameters) before the factory runs, so a plugin reads
  /// typed values and never checks a range its schema states. The object keeps its library
  /// loaded. @throws InputError for parameters the schema refuses; PluginError when the
  /// plugin's factory fails.
  std::shared_ptr<PluginBase> create_base(const std::string& name,
                                          const nlohmann::json& parameters) const;

  /// Typed create(); Interface is PhysicsBackend, DevelopmentStrategy or FitnessFunction.
  template <typename Interface>
  std::shared_ptr<Interface> create(const std::string& name,
                                    const nlohmann::json& parameters) const {
    check_kind(name, PluginKindOf<Interface>::value);
    std::shared_ptr<PluginBase> base = create_base(name, parameters);
    return std::shared_ptr<Interface>(base, static_cast<Interface*>(base.get()));
  }

 /// A loaded library (opaque); shared by the registry and every object created from it.
  struct Library;

 private:
  void check_kind(const std::string& name, PluginKind kind) const;

  std::vector<std::filesystem::path> search_path_;
  std::vector<PluginInfo> plugins_;
  std::vector<std::shared_ptr<Library>> libraries_;  // parallel to plugins_
  std::vector<PluginRefusal> refusals_;
};

}  // namespace morphodev
