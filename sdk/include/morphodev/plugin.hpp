#pragma once

/// @file
/// The one header a plugin author includes. A plugin is one class derived from PhysicsBackend,
/// DevelopmentStrategy or FitnessFunction, constructible from its parameters as JSON, and one
/// MORPHODEV_REGISTER_PLUGIN line in one source file of its shared library:
///
/// @code
/// class Growth final : public morphodev::DevelopmentStrategy {
///  public:
///   explicit Growth(const nlohmann::json& params);
///   morphodev::MorphologyParameters at(const morphodev::DevelopmentClock& clock) const override;
/// };
/// MORPHODEV_REGISTER_PLUGIN(Growth, "development.growth", "1.0.0", kGrowthSchema,
///                           "Linear growth of one morphology parameter")
/// @endcode
///
/// The parameters arrive validated against the schema, with the schema's defaults filled in.

#include <cstddef>
#include <cstring>
#include <exception>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "morphodev/development.hpp"
#include "morphodev/fitness.hpp"
#include "morphodev/layout.hpp"
#include "morphodev/physics.hpp"
#include "morphodev/plugin_base.hpp"
#include "morphodev/version.hpp"

namespace morphodev {

/// What a plugin library tells the loader about itself. Plain C layout: the loader reads it
/// only after the library's ABI version matched.
struct PluginDescriptor {
  /// The ABI version the plugin was built against (kAbiVersion of its headers).
  int abi_version;
  /// A PluginKind value.
  int kind;
  /// Globally unique dotted name, "<kind>.<name>", for example "physics.ode".
  const char* name;
  /// The plugin's own version, "MAJOR.MINOR.PATCH".
  const char* version;
  /// JSON Schema (draft 7) of the plugin's parameters, as JSON text.
  const char* parameters_schema;
  /// One line saying what the plugin does.
  const char* description;
};

/// Signature of the exported ABI probe, the first symbol the loader calls; the layout record
/// (morphodev/layout.hpp) is the second.
using PluginAbiVersionFunction = int();
/// Signature of the exported descriptor accessor.
using PluginDescriptorFunction = const PluginDescriptor*();
/// Signature of the exported factory: parameters as JSON text; on failure returns nullptr and
/// writes a message into error (at most error_size bytes, NUL-terminated).
using PluginCreateFunction = PluginBase*(const char* parameters_json, char* error,
                                         std::size_t error_size);

/// Names of the exported symbols.
inline constexpr const char* kAbiVersionSymbol = "morphodev_plugin_abi_version";
/// Name of the exported descriptor accessor.
inline constexpr const char* kDescriptorSymbol = "morphodev_plugin_descriptor";
/// Name of the exported factory.
inline constexpr const char* kCreateSymbol = "morphodev_plugin_create";

namespace detail {

/// The kind of a plugin class, found from the interface it derives from.
template <typename T>
constexpr int plugin_kind_of() {
  if constexpr (std::is_base_of_v<PhysicsBackend, T>) {
    return static_cast<int>(PluginKind::kPhysics);
  } else if constexpr (std::is_base_of_v<DevelopmentStrategy, T>) {
    return static_cast<int>(PluginKind::kDevelopment);
  } else {
    static_assert(std::is_base_of_v<FitnessFunction, T>,
                  "a plugin class derives from PhysicsBackend, DevelopmentStrategy or "
                  "FitnessFunction");
    return static_cast<int>(PluginKind::kFitness);
  }
}

/// Copies a message into a C buffer, truncating.
inline void copy_error(const char* message, char* error, std::size_t error_size) {
  if (error == nullptr || error_size == 0) return;
  std::strncpy(error, message, error_size - 1);
  error[error_size - 1] = '\0';
}

/// Builds the plugin object; exceptions never cross the library boundary.
template <typename T>
PluginBase* create_plugin(const char* parameters_json, char* error, std::size_t error_size) {
  try {
    const nlohmann::json parameters = nlohmann::json::parse(parameters_json);
    return new T(parameters);
  } catch (const std::exception& e) {
    copy_error(e.what(), error, error_size);
  } catch (...) {
    copy_error("unknown exception", error, error_size);
  }
  return nullptr;
}

}  // namespace detail
}  // namespace morphodev

/// Exports the C entry points of a plugin library: the ABI probe, the layout record, the
/// descriptor and the factory. Use once, in one source file, at global scope.
/// Class: the plugin class; Name: dotted name; Version: "MAJOR.MINOR.PATCH"; Schema: JSON Schema
/// text of the parameters; Description: one line.
#define MORPHODEV_REGISTER_PLUGIN(Class, Name, Version, Schema, Description)                \
  extern "C" __attribute__((visibility("default"))) int morphodev_plugin_abi_version() {    \
    return ::morphodev::kAbiVersion;                                                        \
  }                                                                                         \
  extern "C" __attribute__((visibility("default"))) const ::morphodev::LayoutRecord*        \
  morphodev_plugin_layout() {                                                               \
    return &::morphodev::layout_record();                                                   \
  }                                                                                         \
  extern "C" __attribute__((visibility("default"))) const ::morphodev::PluginDescriptor*    \
  morphodev_plugin_descriptor() {                                                           \
    static const ::morphodev::PluginDescriptor descriptor{                                  \
        ::morphodev::kAbiVersion, ::morphodev::detail::plugin_kind_of<Class>(), Name,       \
        Version, Schema, Description};                                                      \
    return &descriptor;                                                                     \
  }                                                                                         \
  extern "C" __attribute__((visibility("default")))::morphodev::PluginBase*                 \
  morphodev_plugin_create(const char* parameters_json, char* error, std::size_t error_size) { \
    return ::morphodev::detail::create_plugin<Class>(parameters_json, error, error_size);   \
  }
