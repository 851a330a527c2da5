# The physics conformance suite: one Catch2 program checking the physics contract, registered
# once per physics plugin with `--plugin NAME` (tests are named physics_conformance[NAME]:...).
find_package(Threads REQUIRED)
add_executable(test_physics_conformance
  conformance_main.cpp
  conformance_context.cpp
  conformance_test.cpp
  contract_test.cpp
  robot_features_test.cpp)
target_link_libraries(test_physics_conformance PRIVATE Catch2::Catch2 morphodev::core
                                                       Threads::Threads)
target_compile_options(test_physics_conformance PRIVATE ${MORPHODEV_WARNINGS})
target_compile_definitions(test_physics_conformance PRIVATE
  MORPHODEV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  MORPHODEV_BINARY_DIR="${PROJECT_BINARY_DIR}")
# The optional reference-loop interface (a bare loop, for `morphodev bench physics`).
target_sources(test_physics_conformance PRIVATE reference_loop_test.cpp)

# morphodev_add_physics_conformance(<plugin name> <plugin target> [ROBOT file] [SPEC tags]):
# runs the suite on one plugin, optionally on another quadruped file and a subset of the cases.
function(morphodev_add_physics_conformance plugin target)
  cmake_parse_arguments(ARG "" "ROBOT;SPEC" "" ${ARGN})
  set(extra --plugin ${plugin})
  if(ARG_ROBOT)
    list(APPEND extra --robot ${ARG_ROBOT})
  endif()
  if(TARGET ${target})
    add_dependencies(test_physics_conformance ${target})
    catch_discover_tests(test_physics_conformance
      TEST_SPEC ${ARG_SPEC}
      TEST_PREFIX "physics_conformance[${plugin}]:"
      EXTRA_ARGS ${extra}
      PROPERTIES ENVIRONMENT "MORPHODEV_PLUGIN_PATH=")
  endif()
endfunction()

morphodev_add_physics_conformance(physics.ode morphodev_plugin_physics_ode)
morphodev_add_physics_conformance(physics.simbody morphodev_plugin_physics_simbody)
morphodev_add_physics_conformance(physics.mujoco morphodev_plugin_physics_mujoco)
