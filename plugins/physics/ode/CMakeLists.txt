# physics.ode: the Open Dynamics Engine backend (boxes, hinges, sliders, servo motors, ground contact).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

# The model and simulation, shared by the plugin module and its tests.
add_library(morphodev_physics_ode_impl STATIC
  src/ode_parameters.cpp
  src/ode_runtime.cpp
  src/body_groups.cpp
  src/collision_filter.cpp
  src/ode_model.cpp
  src/ode_simulation.cpp
  src/ode_bare_loop.cpp)
target_include_directories(morphodev_physics_ode_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(morphodev_physics_ode_impl PUBLIC morphodev::sdk PkgConfig::ODE)
target_compile_options(morphodev_physics_ode_impl PRIVATE ${MORPHODEV_WARNINGS})
set_target_properties(morphodev_physics_ode_impl PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                          VISIBILITY_INLINES_HIDDEN ON)

morphodev_add_plugin(morphodev_plugin_physics_ode
  SOURCES src/ode_backend.cpp
  LIBRARIES morphodev_physics_ode_impl)

if(MORPHODEV_BUILD_TESTS)
  add_subdirectory(tests)
endif()
