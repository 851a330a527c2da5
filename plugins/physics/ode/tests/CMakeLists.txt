# Unit tests of the ODE plugin's parts, linked with its implementation library.
morphodev_add_test(test_plugin_physics_ode
  SOURCES ode_parameters_test.cpp body_groups_test.cpp ode_simulation_test.cpp
    ode_bare_loop_test.cpp
  LIBRARIES morphodev_physics_ode_impl)
target_include_directories(test_plugin_physics_ode PRIVATE
  "${PROJECT_SOURCE_DIR}/tests/physics_conformance")
