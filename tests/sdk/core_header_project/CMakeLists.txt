# Plugins that include a core header, and a program that uses the core on purpose, built against
# an installed morphodev. Each plugin must fail to compile: morphodev_add_plugin() links only
# morphodev::sdk, whose include path holds no core header. With -DWITH_CORE=ON the program
# links morphodev::core and must build.
cmake_minimum_required(VERSION 3.21)
project(morphodev_core_header_fixture LANGUAGES CXX)

option(WITH_CORE "Also build a program against morphodev::core" OFF)
if(WITH_CORE)
  find_package(morphodev 0.1 REQUIRED COMPONENTS sdk core)
  add_executable(uses_core uses_core.cpp)
  target_link_libraries(uses_core PRIVATE morphodev::core)
else()
  find_package(morphodev 0.1 REQUIRED COMPONENTS sdk)
endif()

morphodev_add_plugin(includes_genome SOURCES includes_genome.cpp NO_INSTALL)
morphodev_add_plugin(includes_registry SOURCES includes_registry.cpp NO_INSTALL)
set_target_properties(includes_genome includes_registry PROPERTIES EXCLUDE_FROM_ALL ON)
