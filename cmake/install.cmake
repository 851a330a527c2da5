# Install and export: the SDK headers, the morphodev program, the plugins, the schemas and a
# package config so that out-of-tree plugins do find_package(morphodev) and morphodev_add_plugin().
include(CMakePackageConfigHelpers)

install(DIRECTORY core/include/morphodev DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS morphodev_sdk EXPORT morphodevTargets)
install(TARGETS morphodev RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY schemas/ DESTINATION ${CMAKE_INSTALL_DATADIR}/morphodev/schemas)

set(MORPHODEV_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/morphodev)
install(EXPORT morphodevTargets NAMESPACE morphodev:: DESTINATION ${MORPHODEV_CMAKE_DIR})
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
  DESTINATION ${MORPHODEV_CMAKE_DIR})

# The analysis scripts that `morphodev analyze` runs with Debian's /usr/bin/python3.
install(DIRECTORY tools/analysis/ DESTINATION ${CMAKE_INSTALL_DATADIR}/morphodev/analysis
  PATTERN "__pycache__" EXCLUDE)
