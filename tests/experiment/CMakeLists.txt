morphodev_add_test(experiment_tests SOURCES runner_test.cpp evaluator_test.cpp fitness_cache_test.cpp
  robustness_test.cpp replay_test.cpp result_files_test.cpp
  test_support.cpp)

# The real program, killed with SIGKILL mid-run and resumed, ends bit-identical to a clean run.
add_test(NAME experiment:kill_and_resume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kill_and_resume.sh $<TARGET_FILE:morphodev>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/resume.json ${CMAKE_CURRENT_BINARY_DIR}/kill_and_resume)
set_tests_properties(experiment:kill_and_resume PROPERTIES ENVIRONMENT "MORPHODEV_PLUGIN_PATH=")

# --reuse-generations is checked on the command line (exit code 2, option and range named).
add_test(NAME experiment:reuse_window_refused
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reuse_window_cli.sh $<TARGET_FILE:morphodev>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny.json)

if(MORPHODEV_WITH_MPI)
  # Two MPI ranks on loopback give the same files as one process.
  add_test(NAME experiment:mpi_equals_single_process
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/mpi_equivalence.sh $<TARGET_FILE:morphodev>
            ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny.json ${CMAKE_CURRENT_BINARY_DIR}/mpi ${MPIEXEC_EXECUTABLE})
  set_tests_properties(experiment:mpi_equals_single_process PROPERTIES
    ENVIRONMENT "${MORPHODEV_MPI_TEST_ENVIRONMENT}" PROCESSORS 2)
endif()

# Results re-evaluate on the robot recorded in OUT/experiment.json after the robot file changes.
add_test(NAME experiment:robot_file_changed
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/robot_change_test.py $<TARGET_FILE:morphodev>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny.json
          ${PROJECT_SOURCE_DIR}/experiments/robots/quadruped_8dof.json
          ${CMAKE_CURRENT_BINARY_DIR}/robot_change)
set_tests_properties(experiment:robot_file_changed PROPERTIES
  ENVIRONMENT "MORPHODEV_PLUGIN_PATH=;PYTHONDONTWRITEBYTECODE=1")

# bench study runs whole runs by default and its prediction follows from what it measured.
add_test(NAME experiment:bench_study
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_study_cli_test.py $<TARGET_FILE:morphodev>
          ${CMAKE_CURRENT_SOURCE_DIR}/data/tiny.json ${PROJECT_SOURCE_DIR}/experiments/paper_2020/suite.json)
set_tests_properties(experiment:bench_study PROPERTIES
  ENVIRONMENT "MORPHODEV_PLUGIN_PATH=;PYTHONDONTWRITEBYTECODE=1" PROCESSORS 2)
