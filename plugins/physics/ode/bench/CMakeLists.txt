# morphodev_bench_ode_bare: the bare ODE loop that `morphodev bench physics` measures the engine
# against. Raw ODE calls only (no plugin, no virtual calls); the core is linked just to load the
# robot file. Lands beside the morphodev program, where the bench looks for it.
find_package(TBB REQUIRED)
add_executable(morphodev_bench_ode_bare bare_ode_bench.cpp)
target_link_libraries(morphodev_bench_ode_bare PRIVATE morphodev_physics_ode_impl morphodev::core
                                                      TBB::tbb)
target_compile_options(morphodev_bench_ode_bare PRIVATE ${MORPHODEV_WARNINGS})
set_target_properties(morphodev_bench_ode_bare PROPERTIES
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
install(TARGETS morphodev_bench_ode_bare RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Building the program builds its reference loop too, so `morphodev bench physics` finds it.
if(TARGET morphodev)
  add_dependencies(morphodev morphodev_bench_ode_bare)
endif()
