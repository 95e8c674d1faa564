# HAL fuzz targets (issue 8): the candump parser and every frame decoder.
# With RAMO_FUZZ (the `fuzz` preset, clang): libFuzzer targets, each run briefly as a test
# on its committed seed corpus (new inputs go to a corpus in the build tree, never into the
# source tree). Without it: the same targets, linked with a driver that runs the seed
# corpus and seeded random inputs once.
set(_ramo_hal_fuzz_targets hal_candump hal_cia402 hal_skin)
if(RAMO_FUZZ AND TARGET ramo_hal)
  target_compile_options(ramo_hal PRIVATE -fsanitize=fuzzer-no-link)
endif()
foreach(_t IN LISTS _ramo_hal_fuzz_targets)
  set(_seed ${CMAKE_CURRENT_LIST_DIR}/corpus/${_t})
  if(RAMO_FUZZ)
    add_executable(fuzz_${_t} ${CMAKE_CURRENT_LIST_DIR}/fuzz_${_t}.cpp)
    target_compile_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
    set(_work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${_t})
    file(MAKE_DIRECTORY ${_work})
    add_test(NAME fuzz_${_t} COMMAND fuzz_${_t} -max_total_time=10 -runs=200000 -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash_${_t}_ ${_work} ${_seed})
  else()
    add_executable(fuzz_${_t} ${CMAKE_CURRENT_LIST_DIR}/fuzz_${_t}.cpp)
    target_link_libraries(fuzz_${_t} PRIVATE ramo_fuzz_corpus_main)  # main(), tests/fuzz/CMakeLists.txt
    add_test(NAME fuzz_${_t} COMMAND fuzz_${_t} ${_seed})
  endif()
  target_link_libraries(fuzz_${_t} PRIVATE ramo::hal ramo::options)
  target_include_directories(fuzz_${_t} PRIVATE ${CMAKE_CURRENT_LIST_DIR})
  set_tests_properties(fuzz_${_t} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()
