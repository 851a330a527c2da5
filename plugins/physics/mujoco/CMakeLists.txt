# physics.mujoco: the MuJoCo backend (Debian's libmujoco-dev 2.2.2), models built as MJCF text.
# Debian's mujocoConfig.cmake (2.2.2-3) lists /usr/include/libqhull_r/, which libmujoco-dev does
# not install, and there is no pkg-config file: find the header and the library directly.
find_path(MUJOCO_INCLUDE_DIR mujoco/mujoco.h REQUIRED)
find_library(MUJOCO_LIBRARY mujoco REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

# The model and simulation, shared by the plugin module and its tests.
add_library(morphodev_physics_mujoco_impl STATIC
  mujoco_parameters.cpp
  mujoco_model.cpp
  mujoco_simulation.cpp)
target_include_directories(morphodev_physics_mujoco_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(morphodev_physics_mujoco_impl SYSTEM PUBLIC ${MUJOCO_INCLUDE_DIR})
target_link_libraries(morphodev_physics_mujoco_impl PUBLIC morphodev::sdk ${MUJOCO_LIBRARY}
                                                           Eigen3::Eigen)
target_compile_options(morphodev_physics_mujoco_impl PRIVATE ${MORPHODEV_WARNINGS})
set_target_properties(morphodev_physics_mujoco_impl PROPERTIES CXX_VISIBILITY_PRESET hidden
                                                             VISIBILITY_INLINES_HIDDEN ON)

morphodev_add_plugin(morphodev_plugin_physics_mujoco
  SOURCES mujoco_backend.cpp
  LIBRARIES morphodev_physics_mujoco_impl)

if(MORPHODEV_BUILD_TESTS)
  add_subdirectory(tests)
endif()
