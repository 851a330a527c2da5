cmake_minimum_required(VERSION 3.21)
project(morphodev VERSION 0.1.0 LANGUAGES CXX)

option(MORPHODEV_BUILD_TESTS "Build the Catch2 tests" ON)
option(MORPHODEV_WITH_SIMBODY "Build the Simbody physics plugin" ON)
option(MORPHODEV_WITH_MUJOCO "Build the MuJoCo physics plugin" ON)
option(MORPHODEV_WITH_MPI "Build MPI support into the morphodev executable" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
set(MORPHODEV_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/morphodev/plugins")
set(MORPHODEV_BUILD_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins")
set(MORPHODEV_SCHEMA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/schemas")

find_package(nlohmann_json 3.9 REQUIRED)
find_package(Boost 1.70 REQUIRED COMPONENTS filesystem)
find_package(TBB REQUIRED)
find_package(CLI11 REQUIRED)
find_package(valijson REQUIRED)
if(MORPHODEV_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

set(MORPHODEV_WARNINGS -Wall -Wextra -Wpedantic)

include(cmake/sanitize.cmake)
include(cmake/morphodev_add_plugin.cmake)
if(MORPHODEV_BUILD_TESTS)
  enable_testing()
  include(cmake/morphodev_testing.cmake)
endif()

add_subdirectory(sdk)
add_subdirectory(core)
add_subdirectory(plugins)

# The program and every plugin, without the tests: what `tools/run` builds.
get_property(MORPHODEV_ALL_PLUGINS GLOBAL PROPERTY MORPHODEV_PLUGIN_TARGETS)
add_custom_target(morphodev_runtime DEPENDS morphodev ${MORPHODEV_ALL_PLUGINS})

if(MORPHODEV_BUILD_TESTS)
  add_subdirectory(tests)
endif()

include(cmake/install.cmake)
