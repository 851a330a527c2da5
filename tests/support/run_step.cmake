# run(<step> <command...>): runs a command in a cmake -P test script; stops the script with the
# command's output when it fails.
function(run step)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "${step} failed (${code}):\n${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${step}: ok")
endfunction()
