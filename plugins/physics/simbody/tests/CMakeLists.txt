# Unit tests of physics.simbody (the contract tests are in tests/physics_conformance/, whose
# hand-built robots these use too).
add_executable(morphodev_simbody_driver simbody_driver.cpp)
target_link_libraries(morphodev_simbody_driver PRIVATE morphodev_physics_simbody_impl)
target_compile_options(morphodev_simbody_driver PRIVATE ${MORPHODEV_WARNINGS})

morphodev_add_test(test_physics_simbody
  SOURCES simbody_plugin_test.cpp
  LIBRARIES morphodev_physics_simbody_impl)
foreach(target morphodev_simbody_driver test_physics_simbody)
  target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}/tests/physics_conformance")
endforeach()
