# Install and export, in three components:
#   sdk      the plugin SDK alone: its headers in <includedir>/morphodev/, the morphodev::sdk
#            target, the package config and morphodev_add_plugin(); all an out-of-tree plugin
#            needs (`cmake --install build --component sdk`).
#   core     the core's own API: its headers in <includedir>/morphodev-core/morphodev/ (not on a
#            plugin's include path) and the static library, as morphodev::core
#            (`find_package(morphodev COMPONENTS core)`).
#   (unnamed) the morphodev program, the built-in plugins, the schemas and the analysis scripts.
# A plain `cmake --install build` installs all three.
include(CMakePackageConfigHelpers)

set(MORPHODEV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/morphodev)

install(DIRECTORY sdk/include/morphodev DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT sdk)
install(TARGETS morphodev_sdk EXPORT morphodevSdkTargets COMPONENT sdk)
install(EXPORT morphodevSdkTargets NAMESPACE morphodev:: DESTINATION ${MORPHODEV_CMAKE_DIR}
        COMPONENT sdk)

install(DIRECTORY core/include/morphodev DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/morphodev-core
        COMPONENT core)
install(TARGETS morphodev_core EXPORT morphodevCoreTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT core)
install(EXPORT morphodevCoreTargets NAMESPACE morphodev:: DESTINATION ${MORPHODEV_CMAKE_DIR}
        COMPONENT core)

install(TARGETS morphodev RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY schemas/ DESTINATION ${CMAKE_INSTALL_DATADIR}/morphodev/schemas)

configure_package_config_file(cmake/morphodevConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/morphodevConfig.cmake
  INSTALL_DESTINATION ${MORPHODEV_CMAKE_DIR}
  PATH_VARS MORPHODEV_PLUGIN_INSTALL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/morphodevConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/morphodevConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/morphodevConfigVersion.cmake
  cmake/morphodev_add_plugin.cmake
  DESTINATION ${MORPHODEV_CMAKE_DIR} COMPONENT sdk)

# The analysis scripts that `morphodev analyze` runs with Debian's /usr/bin/python3.
install(DIRECTORY tools/analysis/ DESTINATION ${CMAKE_INSTALL_DATADIR}/morphodev/analysis
  PATTERN "__pycache__" EXCLUDE)
