# morphodev_add_test(<name> SOURCES <src>... [LIBRARIES <lib>...])
#
# A Catch2 test program linked with morphodev::core; each TEST_CASE becomes one CTest test.
find_package(Catch2 REQUIRED)
include(Catch)

if(NOT TARGET morphodev_catch_main)
  add_library(morphodev_catch_main STATIC "${PROJECT_SOURCE_DIR}/tests/catch_main.cpp")
  target_link_libraries(morphodev_catch_main PUBLIC Catch2::Catch2)
endif()

function(morphodev_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE morphodev_catch_main morphodev::core ${ARG_LIBRARIES})
  target_include_directories(${name} PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
  target_compile_options(${name} PRIVATE ${MORPHODEV_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    MORPHODEV_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    MORPHODEV_BINARY_DIR="${PROJECT_BINARY_DIR}")
  catch_discover_tests(${name} TEST_PREFIX "${name}:"
    PROPERTIES ENVIRONMENT "MORPHODEV_PLUGIN_PATH=" ${ARG_PROPERTIES})
endfunction()
