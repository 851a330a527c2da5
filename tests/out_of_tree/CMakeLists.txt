# Installs morphodev into a temporary prefix, builds examples/out_of_tree_plugin against it with
# find_package(morphodev), and checks the installed `morphodev plugins --json` lists the example.
# Needs the whole tree built (cmake --install installs every target).
add_test(NAME out_of_tree_plugin
  COMMAND ${CMAKE_COMMAND}
    -DMORPHODEV_BUILD_DIR=${CMAKE_BINARY_DIR}
    -DEXAMPLE_SOURCE_DIR=${PROJECT_SOURCE_DIR}/examples/out_of_tree_plugin
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_test.cmake)
set_tests_properties(out_of_tree_plugin PROPERTIES
  ENVIRONMENT "MORPHODEV_PLUGIN_PATH="
  TIMEOUT 900
  LABELS "slow;install")
