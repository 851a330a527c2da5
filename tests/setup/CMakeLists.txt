# tools/setup's package list covers every Debian package the build read (tools/setup_check.py),
# and the check fails, naming the package, when a needed package is taken off a copy of the list.
# Needs Ninja's deps log, so only with the Ninja generator; run after the whole build.
if(CMAKE_GENERATOR MATCHES "Ninja")
  set(setup_check ${PROJECT_SOURCE_DIR}/tools/setup_check.py)
  add_test(NAME setup:covered COMMAND /usr/bin/python3 ${setup_check} ${CMAKE_BINARY_DIR})
  if(MORPHODEV_WITH_SIMBODY)
    set(needed_package libeigen3-dev)  # only find_package(Eigen3) for the Simbody plugin reads it
  else()
    set(needed_package libode-dev)
  endif()
  add_test(NAME setup:detects_missing_package
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/setup_check_fails_test.py
                   ${setup_check} ${PROJECT_SOURCE_DIR}/tools/setup ${CMAKE_BINARY_DIR}
                   ${needed_package})
  set_tests_properties(setup:covered setup:detects_missing_package PROPERTIES
                       LABELS setup TIMEOUT 600 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()

# The repository stands alone: no file cites notes kept outside it (docs/study.md has the facts).
add_test(NAME repository:stands_alone
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stands_alone_test.py
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(repository:stands_alone PROPERTIES
                     LABELS setup ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
