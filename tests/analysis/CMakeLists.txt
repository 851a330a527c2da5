# Tests of tools/analysis (Python, run with Debian's /usr/bin/python3; no Catch2).
set(MORPHODEV_ANALYSIS_PYTHON /usr/bin/python3)
set(analysis_env
    "PYTHONPATH=${PROJECT_SOURCE_DIR}/tools/analysis:${CMAKE_CURRENT_SOURCE_DIR}"
    "MORPHODEV_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1")

foreach(module statistics figures partial_results bad_input replay network study_data engines
               cost nodev_factor multineat_compare)
  add_test(NAME analysis:${module}
           COMMAND ${MORPHODEV_ANALYSIS_PYTHON} -m unittest -v test_${module}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(analysis:${module} PROPERTIES ENVIRONMENT "${analysis_env}"
                                                     LABELS analysis TIMEOUT 600)
endforeach()

if(TARGET morphodev)
  foreach(module cli genome_import result_files)
    add_test(NAME analysis:${module}
             COMMAND ${MORPHODEV_ANALYSIS_PYTHON} -m unittest -v test_${module}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
    set_tests_properties(analysis:${module} PROPERTIES
                         ENVIRONMENT "${analysis_env};MORPHODEV_EXE=$<TARGET_FILE:morphodev>"
                         LABELS analysis TIMEOUT 600)
  endforeach()
endif()
