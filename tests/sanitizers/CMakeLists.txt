# ThreadSanitizer builds only (tools/sanitize thread): threads::parallel_for with
# tools/tsan.supp keeps TBB's hand-offs quiet, and a real race between two bodies is still
# reported (docs/reliability.md, "Sanitizers").
if(MORPHODEV_SANITIZE STREQUAL "thread")
  add_executable(tsan_parallel_for_check tsan_parallel_for_check.cpp)
  target_include_directories(tsan_parallel_for_check PRIVATE ${PROJECT_SOURCE_DIR}/core/include)
  target_link_libraries(tsan_parallel_for_check PRIVATE TBB::tbb)
  target_compile_options(tsan_parallel_for_check PRIVATE ${MORPHODEV_WARNINGS})
  add_test(NAME sanitize:tsan_parallel_for_clean COMMAND tsan_parallel_for_check clean)
  set(tsan_environment "TSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tools/tsan.supp")
  set_tests_properties(sanitize:tsan_parallel_for_clean PROPERTIES
    ENVIRONMENT "${tsan_environment}" FAIL_REGULAR_EXPRESSION "ThreadSanitizer")
  # Passes only if TSan reports the race on the shared counter.
  add_test(NAME sanitize:tsan_parallel_for_race COMMAND tsan_parallel_for_check race)
  set_tests_properties(sanitize:tsan_parallel_for_race PROPERTIES ENVIRONMENT "${tsan_environment}"
    PASS_REGULAR_EXPRESSION "SUMMARY: ThreadSanitizer: data race [^\n]*tsan_parallel_for_check")
endif()
