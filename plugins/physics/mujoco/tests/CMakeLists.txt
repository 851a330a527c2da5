# Unit tests of physics.mujoco (the contract tests are in tests/physics_conformance/).
morphodev_add_test(test_plugin_physics_mujoco
  SOURCES mujoco_plugin_test.cpp
  LIBRARIES morphodev_physics_mujoco_impl)
target_include_directories(test_plugin_physics_mujoco PRIVATE
  "${PROJECT_SOURCE_DIR}/tests/physics_conformance")
