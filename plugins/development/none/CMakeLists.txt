morphodev_add_plugin(morphodev_plugin_development_none SOURCES none.cpp)

if(MORPHODEV_BUILD_TESTS)
  morphodev_add_test(test_plugin_development_none SOURCES tests/none_test.cpp)
  add_dependencies(test_plugin_development_none morphodev_plugin_development_none)
endif()
