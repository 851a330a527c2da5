# Fuzz targets for every parser of outside input (docs/reliability.md). With MORPHODEV_FUZZ
# (clang, libFuzzer) each target is a fuzzer and the CTest label `fuzz` fuzzes each for
# MORPHODEV_FUZZ_SECONDS; in every other build each target replays its seeds and regression
# files once (label `fuzz-replay`).
set(MORPHODEV_FUZZ_SECONDS 20 CACHE STRING "Seconds each fuzz target runs under CTest")
set(src ${PROJECT_SOURCE_DIR})
set(valid ${src}/tests/validation/valid)
set(invalid ${src}/tests/validation/invalid)
set(seeds_experiment ${valid} ${invalid} ${src}/tests/experiment/data ${src}/experiments
    ${src}/experiments/paper_2020)
set(seeds_suite ${valid} ${invalid} ${src}/experiments/paper_2020 ${src}/tests/reliability/data)
set(seeds_robot ${src}/experiments/robots ${invalid})
set(seeds_genome ${valid} ${invalid})
set(seeds_checkpoint ${CMAKE_CURRENT_SOURCE_DIR}/seeds/checkpoint)
set(seeds_champion ${valid} ${invalid})
set(seeds_multineat ${CMAKE_CURRENT_SOURCE_DIR}/seeds/multineat ${src}/data/paper_2020)

get_property(fuzz_plugins GLOBAL PROPERTY MORPHODEV_PLUGIN_TARGETS)
foreach(target experiment suite robot genome checkpoint champion multineat)
  set(regressions ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
  if(MORPHODEV_FUZZ)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(fuzz_${target} fuzz_${target}.cpp replay_main.cpp)
  endif()
  target_link_libraries(fuzz_${target} PRIVATE morphodev::core)
  target_include_directories(fuzz_${target} PRIVATE ${src}/core/src/experiment)
  target_compile_definitions(fuzz_${target} PRIVATE MORPHODEV_SOURCE_DIR="${src}")
  if(fuzz_plugins)
    add_dependencies(fuzz_${target} ${fuzz_plugins})
  endif()
  if(MORPHODEV_FUZZ)
    add_test(NAME fuzz:${target}
      COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh $<TARGET_FILE:fuzz_${target}>
              ${MORPHODEV_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR}/work/${target}
              ${regressions} ${seeds_${target}})
    set_tests_properties(fuzz:${target} PROPERTIES LABELS fuzz
      ENVIRONMENT "MORPHODEV_PLUGIN_PATH=")
  else()
    add_test(NAME fuzz_replay:${target}
      COMMAND fuzz_${target} ${regressions} ${seeds_${target}})
    # A regression that hangs again fails at the timeout (the replays take seconds).
    set_tests_properties(fuzz_replay:${target} PROPERTIES LABELS fuzz-replay TIMEOUT 300
      ENVIRONMENT "MORPHODEV_PLUGIN_PATH=")
  endif()
endforeach()
