# The PCD parser under libFuzzer (issue 6): any bytes give points or a ConfigError.
if(RAMO_FUZZ AND RAMO_BUILD_TOOLS)
  add_executable(fuzz_pcd ${CMAKE_CURRENT_LIST_DIR}/pcd_fuzz.cpp)
  target_link_libraries(fuzz_pcd PRIVATE ramo::config ramo::options)
  target_compile_options(fuzz_pcd PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_pcd PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz_pcd COMMAND fuzz_pcd -max_total_time=20 -rss_limit_mb=1024 ${CMAKE_CURRENT_LIST_DIR}/pcd_corpus)
  set_tests_properties(fuzz_pcd PROPERTIES LABELS fuzz)
endif()
