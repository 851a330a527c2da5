# Helpers for cmake -P test scripts that read `morphodev plugins --json`.

# plugin_index(<json> <name> <out_var>): sets <out_var> to the index of plugin <name> in the
# listing's "plugins" array, or -1 when it is not listed.
function(plugin_index json name out_var)
  set(found -1)
  string(JSON count LENGTH "${json}" plugins)
  if(count GREATER 0)
    math(EXPR last "${count} - 1")
    foreach(i RANGE ${last})
      string(JSON plugin_name GET "${json}" plugins ${i} name)
      if(plugin_name STREQUAL name)
        set(found ${i})
      endif()
    endforeach()
  endif()
  set(${out_var} ${found} PARENT_SCOPE)
endfunction()

# morphodev_plugins(<program> <plugin_path> <out_var> <err_var> [args...]): runs
# `<program> plugins [args...]` with MORPHODEV_PLUGIN_PATH=<plugin_path> and sets <out_var> and
# <err_var> to its stdout and stderr; stops the script when it does not exit 0.
function(morphodev_plugins program plugin_path out_var err_var)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env "MORPHODEV_PLUGIN_PATH=${plugin_path}"
                          "${program}" plugins ${ARGN}
                  RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "morphodev plugins ${ARGN} exited with ${code}:\n${out}\n${err}")
  endif()
  set(${out_var} "${out}" PARENT_SCOPE)
  set(${err_var} "${err}" PARENT_SCOPE)
endfunction()
