# cmake -DMORPHODEV_BUILD_DIR=... -DEXAMPLE_SOURCE_DIR=... -DWORK_DIR=... [-DGENERATOR=...]
#       [-DCXX_COMPILER=...] -P out_of_tree_test.cmake
#
# 1. installs the built morphodev tree into WORK_DIR/prefix;
# 2. configures and builds the out-of-tree example against it (CMAKE_PREFIX_PATH);
# 3. runs the installed `morphodev plugins --json` with MORPHODEV_PLUGIN_PATH = the example's
#    build folder and checks development.step is listed from there, beside the installed
#    built-in plugins;
# 4. installs the example into the prefix and checks it is found there without the variable.
cmake_minimum_required(VERSION 3.21)
foreach(var MORPHODEV_BUILD_DIR EXAMPLE_SOURCE_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "out_of_tree_test.cmake: -D${var}=... is required")
  endif()
endforeach()

set(prefix "${WORK_DIR}/prefix")
set(example_build "${WORK_DIR}/example-build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

include("${CMAKE_CURRENT_LIST_DIR}/../support/run_step.cmake")
include("${CMAKE_CURRENT_LIST_DIR}/../support/plugin_listing.cmake")

run("install morphodev" ${CMAKE_COMMAND} --install "${MORPHODEV_BUILD_DIR}" --prefix "${prefix}")

configure("configure the example" "${EXAMPLE_SOURCE_DIR}" "${example_build}")
run("build the example" ${CMAKE_COMMAND} --build "${example_build}")

# The library of plugin <name> in the JSON listing, or "" when absent.
function(library_of json name out_var)
  set(library "")
  plugin_index("${json}" ${name} i)
  if(i GREATER_EQUAL 0)
    string(JSON library GET "${json}" plugins ${i} library)
  endif()
  set(${out_var} "${library}" PARENT_SCOPE)
endfunction()

function(expect_under name library folder)
  file(REAL_PATH "${folder}" real_folder)
  file(REAL_PATH "${library}" real_library)
  string(FIND "${real_library}" "${real_folder}/" at)
  if(library STREQUAL "" OR NOT at EQUAL 0)
    message(FATAL_ERROR "${name}: expected a library under ${folder}, got \"${library}\"")
  endif()
endfunction()

morphodev_plugins("${prefix}/bin/morphodev" "${example_build}" listing err --json)
library_of("${listing}" development.step step_library)
expect_under(development.step "${step_library}" "${example_build}")
foreach(builtin development.none development.growth development.motion_range
                fitness.forward_distance)
  library_of("${listing}" ${builtin} builtin_library)
  expect_under(${builtin} "${builtin_library}" "${prefix}")
endforeach()
message(STATUS "development.step found in the example build: ${step_library}")

run("install the example" ${CMAKE_COMMAND} --install "${example_build}" --prefix "${prefix}")
morphodev_plugins("${prefix}/bin/morphodev" "" listing err --json)
library_of("${listing}" development.step step_library)
expect_under(development.step "${step_library}" "${prefix}")
message(STATUS "development.step found installed: ${step_library}")
