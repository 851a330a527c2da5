# physics.simbody: the Simbody backend (compliant Hunt-Crossley sphere contacts, fixed-step integration).
find_package(Simbody REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

# The model and simulation, shared by the plugin module and its tests.
add_library(morphodev_physics_simbody_impl STATIC
  simbody_parameters.cpp
  simbody_model.cpp
  simbody_simulation.cpp
  servo_force.cpp
  contact_force.cpp
  implicit_euler.cpp)
target_include_directories(morphodev_physics_simbody_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(morphodev_physics_simbody_impl PUBLIC morphodev::sdk SimTKsimbody SimTKmath SimTKcommon Eigen3::Eigen)
target_compile_options(morphodev_physics_simbody_impl PRIVATE ${MORPHODEV_WARNINGS})
# Debian's Simbody is built without NDEBUG, and its State classes change layout with NDEBUG
# (StateImpl.h): every file that includes Simbody headers must be compiled without it, or
# inline State code corrupts memory (updU() crashes in Release builds).
target_compile_options(morphodev_physics_simbody_impl PUBLIC -UNDEBUG)
set_target_properties(morphodev_physics_simbody_impl PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                              VISIBILITY_INLINES_HIDDEN ON)

morphodev_add_plugin(morphodev_plugin_physics_simbody
  SOURCES simbody_backend.cpp
  LIBRARIES morphodev_physics_simbody_impl)

if(MORPHODEV_BUILD_TESTS)
  add_subdirectory(tests)
endif()
