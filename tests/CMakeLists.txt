find_package(GTest REQUIRED)

string(FIND "${CMAKE_CXX_FLAGS}" "-fsanitize" _ramo_sanitized)
if(_ramo_sanitized EQUAL -1)
  set(RAMO_SANITIZED OFF)
else()
  set(RAMO_SANITIZED ON)
endif()

# One precompiled header for every test executable (issue 20): the front end of gtest, gmock,
# Eigen and controller.hpp was paid again by each of the ~55 test files of a preset. It is
# built once in ramo_test_pch and reused (REUSE_FROM) by every ramo_add_test target, so all
# of them must compile with the same flags as ramo_test_pch: the PCH is force-included
# (-include) first in each test file, and GCC falls back to the real headers, with a warning
# that -Werror turns into an error (-Winvalid-pch), if the flags ever differ. ccache caches
# these compiles only with sloppiness pch_defines,time_macros (set below when ccache is the
# launcher). RAMO_TEST_PCH=OFF compiles the tests without it.
option(RAMO_TEST_PCH "Share one precompiled header (gtest, gmock, Eigen, controller.hpp) across the tests" ON)

# test::sourcePath (tests/support/source_path.hpp): the only test file compiled with the
# checkout's path, RAMO_SOURCE_DIR. The tests, benchmarks and recording tools link it and never
# see the path themselves: GCC 12's bogus -Warray-bounds on `std::string(RAMO_SOURCE_DIR) + "/"
# + rel` depends on the literal's length (the checkout path) and the optimisation level, so a
# test that builds its own path can fail in one clone and pass in another. A test that uses
# RAMO_SOURCE_DIR does not compile (it is not defined for them).
add_library(ramo_test_source_path STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/source_path.cpp)
target_compile_definitions(ramo_test_source_path PRIVATE RAMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(ramo_test_source_path PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(ramo_test_source_path PRIVATE ramo::options)

# The test executables' own sources compile at RAMO_TEST_OPTIMIZE (-O1) in Release builds
# (the release and aarch64 presets), not -O3 (issue 20). Only the files of ramo_add_test and
# the PCH they share: the libraries they link (core, hal, firmware, sim, ...), the ramo and
# ramo-firmware binaries the CLI tests run, the examples and the benchmarks keep
# CMAKE_CXX_FLAGS_RELEASE (-O3), and NDEBUG stays as it is. The flag comes after the build
# type's on the command line, so it wins; the PCH gets the same one (-Winvalid-pch).
# Header code a test instantiates itself (Eigen, templates of core's headers) is at -O1 in
# these executables, as in the asan preset. Measured (CPU s, user+sys, no ccache, clean build
# dir): release preset, the 62 test objects and the PCH 426.8 -> 332.3 (all compiles of the
# stage 976.2 -> 881.7; the largest: qp_test 21.9 -> 14.8, learn_test 18.6 -> 14.8,
# firmware_test 17.0 -> 12.0, controller_test 11.0 -> 6.0, the PCH 16.2 -> 15.8: the front
# end dominates); aarch64 preset, 41 objects 316.9 -> 232.1 (stage 583.9 -> 499.1). The tests'
# run time is the libraries': test_firmware 5.78 -> 5.68 CPU s, test_property_qp 5.07 -> 5.10
# (x86-64, -O3 -> -O1 test object, two runs each); whole ctest, on a shared loaded machine:
# release 126.2 -> 138.6 CPU s (121 pass), aarch64 under qemu 336.3 -> 367.6 (50 pass).
# Empty: the build type's flags. The release and aarch64 presets set -O1 (CMakePresets.json).
# It was off by default until the tests stopped building the checkout path themselves: at -O1
# GCC 12 reported its bogus -Warray-bounds on `std::string(RAMO_SOURCE_DIR) + "/" + rel`, and
# which test files depended on the checkout path's length (a clean clone at
# /work/ci/tmp.64A7fmDGGc/ramo failed in campaign_test.cpp:17); now only
# ramo_test_source_path sees the path (test::sourcePath, above).
set(RAMO_TEST_OPTIMIZE "" CACHE STRING "Optimisation flag for the test sources in Release builds, e.g. -O1 (empty = the build type's)")
set(_ramo_test_opt "")
if(RAMO_TEST_OPTIMIZE)
  set(_ramo_test_opt "$<$<CONFIG:Release>:${RAMO_TEST_OPTIMIZE}>")
endif()
if(RAMO_TEST_PCH)
  add_library(ramo_test_pch STATIC ${CMAKE_CURRENT_SOURCE_DIR}/support/test_pch.cpp)
  target_link_libraries(ramo_test_pch PRIVATE ramo::core GTest::gtest_main GTest::gmock ramo::options)
  target_compile_options(ramo_test_pch PRIVATE ${_ramo_test_opt})
  target_precompile_headers(ramo_test_pch PRIVATE <gtest/gtest.h> <gmock/gmock.h> <Eigen/Dense>
                                                  <ramo/core/controller/controller.hpp>)
  set(_ramo_test_launcher "")
  if(CMAKE_CXX_COMPILER_LAUNCHER MATCHES "ccache")
    set(_ramo_test_launcher ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
                            ${CMAKE_CXX_COMPILER_LAUNCHER})
    set_target_properties(ramo_test_pch PROPERTIES CXX_COMPILER_LAUNCHER "${_ramo_test_launcher}")
  endif()
endif()

# Start the long tests first (issue 20): `ctest -j` starts ready tests in descending COST, and
# CI's clean clone has no Testing/Temporary/CTestCostData.txt, so every test has COST 0 and they
# start in definition order. This was tried and reverted once (12ac288) while the stages were
# packed; with the reduced work above the aarch64 stage is ~180 s of which test_firmware alone
# is ~135 s (measured with cost data, so it started first): started in definition order (#18
# of 51) it would end after the rest. Seconds under qemu (test_sim, test_campaign: under
# ASan), measured after the reduction; only the order matters. A developer's rerun uses its
# own cost data instead.
set(_ramo_test_cost_test_firmware 135)
set(_ramo_test_cost_test_sim 125)
set(_ramo_test_cost_test_controller_adversarial 50)
set(_ramo_test_cost_test_campaign 35)
set(_ramo_test_cost_test_property_qp 30)
set(_ramo_test_cost_test_controller 28)
set(_ramo_test_cost_test_alloc_adversarial 20)
set(_ramo_test_cost_test_safe_stop_property 20)
set(_ramo_test_cost_test_qp 17)

# ramo_add_test(name SOURCES a.cpp b.cpp LIBS lib1 lib2 [LABELS l] [NO_PCH])
# NO_PCH: compile without the shared PCH. GCC 12 at -O3 gives false -Wstringop-overflow /
# -Warray-bounds errors inside libstdc++'s std::string::assign (tests/support/chains.hpp,
# mixedSevenDescription()) when the PCH's headers come first: the four tests that call it
# (test_chain, test_collision_hull, test_alloc_core, test_alloc_collision) compile clean in
# their own include order, so they keep it rather than every test losing those warnings.
# Likewise test_alloc_session_replay in the alloc preset (-O2 -g: a false -Warray-bounds in
# std::string at session_replay_alloc_test.cpp:35 with the PCH, none without; that line built
# the checkout path itself and now calls test::sourcePath: not re-checked with the PCH). The asan
# preset uses the PCH too (same flags for the PCH and the tests, so -Winvalid-pch holds).
function(ramo_add_test name)
  cmake_parse_arguments(T "NO_PCH" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main GTest::gmock ramo::options ramo_test_source_path)
  target_compile_options(${name} PRIVATE ${_ramo_test_opt})
  if(RAMO_TEST_PCH AND NOT T_NO_PCH)
    # ramo::core for the PCH's include path (controller.hpp), also in tests that use none of it.
    target_link_libraries(${name} PRIVATE ramo::core)
    target_precompile_headers(${name} REUSE_FROM ramo_test_pch)
    target_compile_options(${name} PRIVATE -Winvalid-pch)
    if(_ramo_test_launcher)
      set_target_properties(${name} PROPERTIES CXX_COMPILER_LAUNCHER "${_ramo_test_launcher}")
    endif()
  endif()
  add_test(NAME ${name} COMMAND ${name})
  if(DEFINED _ramo_test_cost_${name})
    set_tests_properties(${name} PROPERTIES COST ${_ramo_test_cost_${name}})
  endif()
  if(T_LABELS)
    set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}")
    foreach(_label IN LISTS T_LABELS)
      set_property(GLOBAL APPEND PROPERTY RAMO_TESTS_${_label} ${name})
    endforeach()
  endif()
endfunction()

# Reduced work under ASan/UBSan and qemu (issue 20): there a cycle costs ~10-50x its release
# time, and the few tests that repeat the same code path hundreds of times (random trials,
# fault offsets, QP problems) dominated the asan and aarch64 stages. ramo_test_reduced_work(t)
# gives target t RAMO_TEST_REDUCED_WORK=1 in those builds, 0 elsewhere; the test reads it
# through tests/support/reduced_work.hpp and runs a prefix of the same seeded sequence (the
# same code paths, every check still live), while the release build runs the full count.
# Each use says beside it what the release build still checks in full. Only the targets that
# use it get the definition (it is not in the shared PCH, which does not use it).
if(RAMO_SANITIZED OR CMAKE_CROSSCOMPILING)
  set(RAMO_TEST_REDUCED_WORK 1)
else()
  set(RAMO_TEST_REDUCED_WORK 0)
endif()
function(ramo_test_reduced_work)
  foreach(_t IN LISTS ARGN)
    target_compile_definitions(${_t} PRIVATE RAMO_TEST_REDUCED_WORK=${RAMO_TEST_REDUCED_WORK})
  endforeach()
endfunction()

# The cross build's emulator for the cmake -P drivers (expect_exit_code.cmake,
# firmware_replay_cli.cmake), '|'-separated: a ';' list does not survive add_test.
string(REPLACE ";" "|" RAMO_TEST_EMULATOR "${CMAKE_CROSSCOMPILING_EMULATOR}")
add_subdirectory(alloc)
add_subdirectory(unit)
add_subdirectory(property)
if(RAMO_ORACLES AND NOT CMAKE_CROSSCOMPILING)
  add_subdirectory(oracle)
endif()
add_subdirectory(contract)
add_subdirectory(replay)
add_subdirectory(fuzz)
if(RAMO_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# One build target per label (e.g. `ramo_tests_alloc`), so a preset that runs only some
# labels (the alloc-check build runs `alloc`) builds only those executables.
foreach(_label alloc unit property oracle contract replay fuzz)
  get_property(_tests GLOBAL PROPERTY RAMO_TESTS_${_label})
  if(_tests)
    add_custom_target(ramo_tests_${_label} DEPENDS ${_tests})
  endif()
endforeach()
