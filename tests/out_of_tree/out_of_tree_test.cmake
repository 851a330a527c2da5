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

run("install morphodev" ${CMAKE_COMMAND} --install "${MORPHODEV_BUILD_DIR}" --prefix "${prefix}")

configure("configure the example" "${EXAMPLE_SOURCE_DIR}" "${example_build}")
run("build the example" ${CMAKE_COMMAND} --build "${example_build}")

# Runs the installed morphodev plugins --json with MORPHODEV_PLUGIN_PATH=<path>; sets <out_var>.
function(list_plugins plugin_path out_var)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -E env "MORPHODEV_PLUGIN_PATH=${plugin_path}"
            "${prefix}/bin/morphodev" plugins --json
    RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "morphodev plugins --json failed (${code}):\n${out}\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
endfunction()

# The library of plugin <name> in the JSON listing, or "" when absent.
function(library_of json name out_var)
  set(library "")
  string(JSON count LENGTH "${json}" plugins)
  if(count GREATER 0)
    math(EXPR last "${count} - 1")
    foreach(i RANGE ${last})
      string(JSON plugin_name GET "${json}" plugins ${i} name)
      if(plugin_name STREQUAL name)
        string(JSON library GET "${json}" plugins ${i} library)
      endif()
    endforeach()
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

list_plugins("${example_build}" listing)
library_of("${listing}" development.step step_library)
expect_under(development.step "${step_library}" "${example_build}")
foreach(builtin development.none development.growth development.motion_range
                fitness.forward_distance)
  library_of("${listing}" ${builtin} builtin_library)
  expect_under(${builtin} "${builtin_library}" "${prefix}")
endforeach()
message(STATUS "development.step found in the example build: ${step_library}")

run("install the example" ${CMAKE_COMMAND} --install "${example_build}" --prefix "${prefix}")
list_plugins("" listing)
library_of("${listing}" development.step step_library)
expect_under(development.step "${step_library}" "${prefix}")
message(STATUS "development.step found installed: ${step_library}")
