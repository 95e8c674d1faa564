# Loader fuzz targets (issue 19): the bus, task, scenario and campaign YAML loaders and the
# JSON reader of `ramo qp solve`. The contract of each: any bytes load or throw
# config::ConfigError (file:line); any other exception, a crash, UB, a hang or a huge
# allocation is a bug. Same two modes as hal.cmake: with RAMO_FUZZ (the `fuzz` preset,
# clang) libFuzzer targets run briefly as tests on their committed seed corpus (new inputs
# go to a corpus in the build tree); without it, linked with fuzz_corpus_main.cpp, which
# runs the seed corpus and seeded random inputs once.
if(NOT (RAMO_BUILD_TOOLS AND TARGET ramo_config AND TARGET ramo_sim))
  return()
endif()
find_package(nlohmann_json 3 REQUIRED)
set(_ramo_loader_fuzz_targets config_bus config_task sim_scenario sim_campaign qp_json)
set(_ramo_loader_fuzz_libs_config_bus ramo::config)
set(_ramo_loader_fuzz_libs_config_task ramo::config)
set(_ramo_loader_fuzz_libs_sim_scenario ramo::sim)
set(_ramo_loader_fuzz_libs_sim_campaign ramo::sim)
set(_ramo_loader_fuzz_libs_qp_json ramo::core ramo::config nlohmann_json::nlohmann_json)
# The QP reader is compiled into `ramo` (host-sim/cli); the target compiles the same file.
set(_ramo_loader_fuzz_srcs_qp_json ${PROJECT_SOURCE_DIR}/host-sim/cli/qp_json.cpp)
if(RAMO_FUZZ)
  # Coverage feedback from the loaders themselves (yaml-cpp is the system library, uninstrumented).
  target_compile_options(ramo_config PRIVATE -fsanitize=fuzzer-no-link)
  target_compile_options(ramo_sim PRIVATE -fsanitize=fuzzer-no-link)
endif()
foreach(_t IN LISTS _ramo_loader_fuzz_targets)
  set(_seed ${CMAKE_CURRENT_LIST_DIR}/corpus/${_t})
  set(_src ${CMAKE_CURRENT_LIST_DIR}/fuzz_${_t}.cpp ${_ramo_loader_fuzz_srcs_${_t}})
  if(RAMO_FUZZ)
    add_executable(fuzz_${_t} ${_src})
    target_compile_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
    set(_work ${CMAKE_CURRENT_BINARY_DIR}/corpus_${_t})
    file(MAKE_DIRECTORY ${_work})
    add_test(NAME fuzz_${_t} COMMAND fuzz_${_t} -max_total_time=10 -rss_limit_mb=2048 -timeout=5
             -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/crash_${_t}_ ${_work} ${_seed})
  else()
    add_executable(fuzz_${_t} ${_src})
    target_link_libraries(fuzz_${_t} PRIVATE ramo_fuzz_corpus_main)  # main(), tests/fuzz/CMakeLists.txt
    # Random bytes rarely get past the YAML/JSON parser, and each input is a file write:
    # 2000 of them (the libFuzzer preset does the real search).
    add_test(NAME fuzz_${_t} COMMAND fuzz_${_t} -random=2000 ${_seed})
  endif()
  target_link_libraries(fuzz_${_t} PRIVATE ${_ramo_loader_fuzz_libs_${_t}} ramo::options)
  target_include_directories(fuzz_${_t} PRIVATE ${CMAKE_CURRENT_LIST_DIR} ${PROJECT_SOURCE_DIR}/host-sim/cli)
  # The YAML targets place each input beside symbolic links to config/'s folders, so that
  # the shipped relative references (../robots/ur10e.urdf, ../tasks/..., ../scenarios/...) resolve.
  target_compile_definitions(fuzz_${_t} PRIVATE RAMO_CONFIG_DIR="${PROJECT_SOURCE_DIR}/config")
  set_tests_properties(fuzz_${_t} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
