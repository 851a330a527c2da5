morphodev_add_plugin(morphodev_plugin_development_motion_range SOURCES motion_range.cpp)

if(MORPHODEV_BUILD_TESTS)
  # Its defaults, and the cases every LinearDevelopment plugin shares.
  morphodev_add_test(test_plugin_development_motion_range SOURCES tests/motion_range_test.cpp
                     ${PROJECT_SOURCE_DIR}/tests/support/linear_development_test.cpp)
  target_compile_definitions(test_plugin_development_motion_range PRIVATE
                             MORPHODEV_LINEAR_PLUGIN="development.motion_range")
  add_dependencies(test_plugin_development_motion_range morphodev_plugin_development_motion_range)
endif()
