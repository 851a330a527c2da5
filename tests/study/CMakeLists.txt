# tools/reproduce and tools/study (Python, Debian's /usr/bin/python3).
if(TARGET morphodev)
  set(study_env "MORPHODEV_SOURCE_DIR=${PROJECT_SOURCE_DIR}" "MORPHODEV_EXE=$<TARGET_FILE:morphodev>"
                "PYTHONDONTWRITEBYTECODE=1")
  add_test(NAME study:reproduce_tool COMMAND /usr/bin/python3 -m unittest -v test_reproduce
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(study:reproduce_tool PROPERTIES ENVIRONMENT "${study_env}" LABELS study
                                                       TIMEOUT 600)
  # tools/study: a suite run run by run, resumably, published as it goes.
  add_test(NAME study:study_tool COMMAND /usr/bin/python3 -m unittest -v test_study_tool
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(study:study_tool PROPERTIES ENVIRONMENT "${study_env}" LABELS study
                                                   TIMEOUT 600)
  # Every published champion of the study re-runs to its recorded fitness.
  add_test(NAME study:published_champions COMMAND /usr/bin/python3 -m unittest -v
                                                  test_published_champions
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(study:published_champions PROPERTIES ENVIRONMENT "${study_env}"
                                                            LABELS study TIMEOUT 900)
  # The study's published results: the first generations of one run per development kind.
  foreach(published paper_2020 paper_2020_simbody)
    if(EXISTS ${PROJECT_SOURCE_DIR}/results/${published})
      add_test(NAME study:reproduce_published_${published}
               COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/tools/reproduce
                       ${PROJECT_SOURCE_DIR}/results/${published} --generations 3
                       --morphodev $<TARGET_FILE:morphodev>)
      set_tests_properties(study:reproduce_published_${published} PROPERTIES LABELS study
                                                                             TIMEOUT 900)
    endif()
  endforeach()
endif()
