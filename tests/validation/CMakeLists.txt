morphodev_add_test(validation_io_tests SOURCES io_test.cpp)
morphodev_add_test(validation_tests SOURCES corpus_test.cpp config_test.cpp)

# The real program on the whole corpus: exit codes and "FILE: /pointer:" lines.
if(TARGET morphodev)
add_test(NAME validation:morphodev_validate_corpus
         COMMAND ${CMAKE_COMMAND} -DMORPHODEV=$<TARGET_FILE:morphodev>
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_corpus.cmake)
set_tests_properties(validation:morphodev_validate_corpus PROPERTIES ENVIRONMENT "MORPHODEV_PLUGIN_PATH=")
endif()
