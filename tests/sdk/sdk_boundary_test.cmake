# cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DCASE=in_tree|installed
#       [-DGENERATOR=...] [-DCXX_COMPILER=...] -P sdk_boundary_test.cmake
#
# in_tree:   building the fixture plugins that include a core header (tests/sdk/CMakeLists.txt)
#            in this build folder fails, naming the header that was not found.
# installed: 1. `cmake --install --component sdk` installs the SDK headers and nothing else;
#            2. the out-of-tree example plugin builds against that SDK alone;
#            3. plugins that include a core header fail to compile against it;
#            4. with the core component installed too, a program links morphodev::core, and
#               the same plugins still fail to compile.
cmake_minimum_required(VERSION 3.21)
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR CASE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "sdk_boundary_test.cmake: -D${var}=... is required")
  endif()
endforeach()

include("${CMAKE_CURRENT_LIST_DIR}/../support/run_step.cmake")

# Building <target> in <build> must fail because <header> is not on the include path.
function(expect_missing_header build target header)
  execute_process(COMMAND ${CMAKE_COMMAND} --build "${build}" --target ${target}
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REPLACE "." "\\." header_regex "${header}")
  if(code EQUAL 0)
    message(FATAL_ERROR "${target} built, but it includes ${header}, which is not in the SDK")
  endif()
  if(NOT "${out}${err}" MATCHES "${header_regex}['\"]?:? (No such file|file not found)")
    message(FATAL_ERROR "${target} failed, but not for a missing ${header}:\n${out}\n${err}")
  endif()
  message(STATUS "${target}: refused at compile time (${header} not found)")
endfunction()


if(CASE STREQUAL "in_tree")
  expect_missing_header("${BUILD_DIR}" fixture_sdk_includes_genome morphodev/neat/genome.hpp)
  expect_missing_header("${BUILD_DIR}" fixture_sdk_includes_registry
                        morphodev/plugin_registry.hpp)
  return()
endif()
if(NOT CASE STREQUAL "installed")
  message(FATAL_ERROR "sdk_boundary_test.cmake: unknown CASE ${CASE}")
endif()

set(prefix "${WORK_DIR}/prefix")
set(fixture "${SOURCE_DIR}/tests/sdk/core_header_project")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

# 1. The SDK alone: exactly the SDK's headers, no library, no program.
run("install the sdk component" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --component sdk
    --prefix "${prefix}")
file(GLOB_RECURSE installed_headers RELATIVE "${prefix}/include" "${prefix}/include/*")
file(GLOB_RECURSE sdk_headers RELATIVE "${SOURCE_DIR}/sdk/include" "${SOURCE_DIR}/sdk/include/*")
list(SORT installed_headers)
list(SORT sdk_headers)
if(NOT installed_headers STREQUAL sdk_headers)
  message(FATAL_ERROR "the sdk component installed the headers\n  ${installed_headers}\n"
                      "expected the SDK's\n  ${sdk_headers}")
endif()
file(GLOB_RECURSE installed_binaries "${prefix}/bin/*" "${prefix}/lib/*.a" "${prefix}/lib/*.so")
if(installed_binaries)
  message(FATAL_ERROR "the sdk component installed binaries: ${installed_binaries}")
endif()
message(STATUS "sdk component: ${installed_headers}")

# 2. A real plugin builds against the SDK alone.
configure("configure the example against the SDK" "${SOURCE_DIR}/examples/out_of_tree_plugin"
          "${WORK_DIR}/example-build")
run("build the example against the SDK" ${CMAKE_COMMAND} --build "${WORK_DIR}/example-build")

# 3. Plugins that include a core header do not compile.
configure("configure the fixture against the SDK" "${fixture}" "${WORK_DIR}/sdk-build")
expect_missing_header("${WORK_DIR}/sdk-build" includes_genome morphodev/neat/genome.hpp)
expect_missing_header("${WORK_DIR}/sdk-build" includes_registry morphodev/plugin_registry.hpp)

# 4. With the core installed beside it: the core's API is usable, but not from a plugin.
run("install the core component" ${CMAKE_COMMAND} --install "${BUILD_DIR}" --component core
    --prefix "${prefix}")
configure("configure the fixture with the core" "${fixture}" "${WORK_DIR}/core-build"
          -DWITH_CORE=ON)
run("build a program against morphodev::core" ${CMAKE_COMMAND} --build "${WORK_DIR}/core-build"
    --target uses_core)
run("run the program" "${WORK_DIR}/core-build/uses_core")
expect_missing_header("${WORK_DIR}/core-build" includes_genome morphodev/neat/genome.hpp)
expect_missing_header("${WORK_DIR}/core-build" includes_registry morphodev/plugin_registry.hpp)
