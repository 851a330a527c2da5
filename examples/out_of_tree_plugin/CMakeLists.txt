# A morphodev plugin built outside the morphodev tree, against an installed morphodev:
#
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<morphodev prefix>
#   cmake --build build
#   MORPHODEV_PLUGIN_PATH=$PWD/build morphodev plugins
cmake_minimum_required(VERSION 3.21)
project(morphodev_step_plugin VERSION 1.0.0 LANGUAGES CXX)

include(GNUInstallDirs)
find_package(morphodev 0.1 REQUIRED)

# Builds libmorphodev_plugin_development_step.so in this build folder; `cmake --install`
# puts it into <prefix>/lib/morphodev/plugins, where a morphodev installed there finds it.
morphodev_add_plugin(morphodev_plugin_development_step SOURCES step.cpp)
