# The SDK boundary: a plugin that includes a core header fails to compile, in this tree and
# against an installed morphodev; the SDK installs on its own and suffices for a plugin.

# In-tree plugins that include a core header; built only by the test, which expects failure.
foreach(case genome registry)
  add_library(fixture_sdk_includes_${case} MODULE EXCLUDE_FROM_ALL
              core_header_project/includes_${case}.cpp)
  target_link_libraries(fixture_sdk_includes_${case} PRIVATE morphodev::sdk)
endforeach()

set(sdk_test_args
  -DBUILD_DIR=${CMAKE_BINARY_DIR}
  -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
  -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
  -DGENERATOR=${CMAKE_GENERATOR}
  -DCXX_COMPILER=${CMAKE_CXX_COMPILER})
add_test(NAME sdk_core_header_refused_in_tree
  COMMAND ${CMAKE_COMMAND} ${sdk_test_args} -DCASE=in_tree
          -P ${CMAKE_CURRENT_SOURCE_DIR}/sdk_boundary_test.cmake)
add_test(NAME sdk_installed_alone
  COMMAND ${CMAKE_COMMAND} ${sdk_test_args} -DCASE=installed
          -P ${CMAKE_CURRENT_SOURCE_DIR}/sdk_boundary_test.cmake)
set_tests_properties(sdk_core_header_refused_in_tree sdk_installed_alone PROPERTIES
  TIMEOUT 600 LABELS "install")
# The in-tree case runs the build tool in this build folder.
set_tests_properties(sdk_core_header_refused_in_tree PROPERTIES RESOURCE_LOCK morphodev_build_dir)
