# run(<step> <command...>): runs a command in a cmake -P test script; stops the script with the
# command's output when it fails.
function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${step} failed (${code}):\n${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${step}: ok")
endfunction()

# configure(<step> <source> <build> [args...]): configures a project against the prefix
# ${WORK_DIR}/prefix, with the test's GENERATOR and CXX_COMPILER when given.
function(configure step source build)
  set(args -S "${source}" -B "${build}" -DCMAKE_BUILD_TYPE=Release
           "-DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix" ${ARGN})
  if(GENERATOR)
    list(APPEND args -G "${GENERATOR}")
  endif()
  if(CXX_COMPILER)
    list(APPEND args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
  endif()
  run("${step}" ${CMAKE_COMMAND} ${args})
endfunction()
