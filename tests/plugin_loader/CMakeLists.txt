# Loader tests against fixture plugins (good and broken on purpose) built into their own folders.
add_subdirectory(fixtures)

morphodev_add_test(test_plugin_loader SOURCES refusals_test.cpp loading_test.cpp)
target_compile_definitions(test_plugin_loader PRIVATE
  MORPHODEV_FIXTURE_PLUGIN_DIR="${MORPHODEV_FIXTURE_PLUGIN_DIR}")
add_dependencies(test_plugin_loader ${MORPHODEV_FIXTURE_TARGETS})

# The morphodev plugins command: the built-ins are listed, the broken fixtures are refused with
# their reasons while the program keeps running.
foreach(case builtins fixtures)
  add_test(NAME plugins_command_${case}
    COMMAND ${CMAKE_COMMAND} -DMORPHODEV=$<TARGET_FILE:morphodev>
            -DFIXTURE_DIR=${MORPHODEV_FIXTURE_PLUGIN_DIR} -DCASE=${case}
            -P ${CMAKE_CURRENT_SOURCE_DIR}/plugins_command_test.cmake)
endforeach()
