# Reliability: one writer per folder, signals, damaged results, write failures, misbehaving
# plugins, limits. Each fault has a test that fails without its fix (docs/reliability.md).
set(reliability_data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(reliability_work ${CMAKE_CURRENT_BINARY_DIR}/work)

function(reliability_script name script)
  add_test(NAME reliability:${name}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:morphodev> ${ARGN})
  set_tests_properties(reliability:${name} PROPERTIES ENVIRONMENT "MORPHODEV_PLUGIN_PATH="
    LABELS reliability)
endfunction()

reliability_script(second_writer second_writer.sh ${reliability_data}/long.json
  ${reliability_work}/second_writer)
foreach(signal INT TERM)
  reliability_script(sig${signal} signal_stop.sh ${reliability_data}/long.json
    ${reliability_work}/sig${signal} ${signal})
endforeach()
if(MORPHODEV_WITH_MPI)
  # The same signals sent to mpirun with 2 ranks on loopback.
  foreach(signal INT TERM)
    reliability_script(mpi_sig${signal} mpi_signal_stop.sh ${reliability_data}/long.json
      ${reliability_work}/mpi_sig${signal} ${MPIEXEC_EXECUTABLE} ${signal})
    set_tests_properties(reliability:mpi_sig${signal} PROPERTIES PROCESSORS 2
      ENVIRONMENT "${MORPHODEV_MPI_TEST_ENVIRONMENT}")
  endforeach()
endif()
reliability_script(damaged_results damaged_results.sh
  ${PROJECT_SOURCE_DIR}/tests/experiment/data/tiny.json ${reliability_data}/two.json
  ${reliability_work}/damaged_results)

# A fitness plugin that throws, returns NaN, hangs or segfaults on request (environment).
add_library(fixture_misbehaving MODULE fixtures/misbehaving_fitness.cpp)
target_link_libraries(fixture_misbehaving PRIVATE morphodev::sdk)
target_compile_options(fixture_misbehaving PRIVATE ${MORPHODEV_WARNINGS})
set_target_properties(fixture_misbehaving PROPERTIES CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/reliability_plugins/misbehaving")
# In sanitizer builds the sanitizer reports the segfault, not morphodev's crash message.
set(misbehaving_environment
  "MORPHODEV_PLUGIN_PATH=${CMAKE_BINARY_DIR}/reliability_plugins/misbehaving"
  "MORPHODEV_SANITIZED=${MORPHODEV_ACTIVE_SANITIZERS}")
foreach(mode throw nan segfault hang)
  reliability_script(plugin_${mode} misbehaving_plugin.sh ${reliability_data}/misbehave.json
    ${reliability_work}/plugin_${mode} ${mode})
  set_tests_properties(reliability:plugin_${mode} PROPERTIES
    ENVIRONMENT "${misbehaving_environment}")
endforeach()

reliability_script(write_failures write_failures.sh
  ${PROJECT_SOURCE_DIR}/tests/experiment/data/tiny.json ${reliability_work}/write_failures)
set_tests_properties(reliability:write_failures PROPERTIES RUN_SERIAL ON)

morphodev_add_test(reliability_tests
  SOURCES output_lock_test.cpp ${PROJECT_SOURCE_DIR}/tests/experiment/test_support.cpp)
target_include_directories(reliability_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/experiment)
