file(GLOB MORPHODEV_NEAT_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
morphodev_add_test(neat_tests SOURCES ${MORPHODEV_NEAT_TEST_SOURCES})

if(TARGET morphodev)
  add_test(NAME neat:bench_neat_cli
           COMMAND /usr/bin/python3 -m unittest -v test_bench_neat_cli
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(neat:bench_neat_cli PROPERTIES
                       ENVIRONMENT "MORPHODEV_EXE=$<TARGET_FILE:morphodev>;PYTHONDONTWRITEBYTECODE=1"
                       TIMEOUT 600)
endif()
