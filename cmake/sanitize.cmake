# Sanitizer and fuzzing builds (docs/reliability.md). Use a separate build folder for each.
#   -DMORPHODEV_SANITIZE=address,undefined   AddressSanitizer + UndefinedBehaviorSanitizer
#   -DMORPHODEV_SANITIZE=thread              ThreadSanitizer
#   -DMORPHODEV_FUZZ=ON                      libFuzzer targets (clang), with ASan + UBSan
set(MORPHODEV_SANITIZE "" CACHE STRING "Sanitizers to build with: address,undefined or thread")
option(MORPHODEV_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

if(MORPHODEV_SANITIZE)
  # -g1: function names and line numbers in the reports, with less debug information to build.
  add_compile_options(-fsanitize=${MORPHODEV_SANITIZE} -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=${MORPHODEV_SANITIZE})
  if(MORPHODEV_SANITIZE MATCHES "undefined")
    # Undefined behaviour fails the test instead of printing a line and going on.
    add_compile_options(-fno-sanitize-recover=undefined)
  endif()
endif()

if(MORPHODEV_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "MORPHODEV_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# The sanitizers the build runs under ("" without): tests of crashes expect the sanitizer's
# report then, not morphodev's own crash message.
set(MORPHODEV_ACTIVE_SANITIZERS "${MORPHODEV_SANITIZE}")
if(MORPHODEV_FUZZ)
  set(MORPHODEV_ACTIVE_SANITIZERS "address,undefined")
endif()

# Environment for tests that start mpirun (no plugin path from outside). Under ASan without
# leak detection: Open MPI leaves its own allocations at MPI_Finalize, in components it has
# unloaded by then, so no leak suppression can name them (docs/reliability.md, "Sanitizers");
# address errors and undefined behaviour still fail the test.
set(MORPHODEV_MPI_TEST_ENVIRONMENT "MORPHODEV_PLUGIN_PATH=")
if(MORPHODEV_ACTIVE_SANITIZERS MATCHES "address")
  list(APPEND MORPHODEV_MPI_TEST_ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
