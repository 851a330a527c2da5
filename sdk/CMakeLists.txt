# The plugin SDK: header-only, everything a plugin includes and links, and nothing else.
# Its headers live in sdk/include/morphodev/ and are installed on their own (install component
# `sdk`); the core's headers are not on a plugin's include path, so a plugin that includes one
# fails to compile.
add_library(morphodev_sdk INTERFACE)
add_library(morphodev::sdk ALIAS morphodev_sdk)
set_target_properties(morphodev_sdk PROPERTIES EXPORT_NAME sdk)
target_include_directories(morphodev_sdk INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(morphodev_sdk INTERFACE nlohmann_json::nlohmann_json)
target_compile_features(morphodev_sdk INTERFACE cxx_std_17)
