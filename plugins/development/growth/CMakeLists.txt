morphodev_add_plugin(morphodev_plugin_development_growth SOURCES growth.cpp)

if(MORPHODEV_BUILD_TESTS)
  # Its defaults, and the cases every LinearDevelopment plugin shares.
  morphodev_add_test(test_plugin_development_growth SOURCES tests/growth_test.cpp
                     ${PROJECT_SOURCE_DIR}/tests/support/linear_development_test.cpp)
  target_compile_definitions(test_plugin_development_growth PRIVATE
                             MORPHODEV_LINEAR_PLUGIN="development.growth")
  add_dependencies(test_plugin_development_growth morphodev_plugin_development_growth)
endif()
