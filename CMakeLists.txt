cmake_minimum_required(VERSION 3.25)
project(ramo VERSION 0.1.0 DESCRIPTION "Reactive Approach Motions towards allowable manifolds" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(RAMO_WERROR "Treat warnings as errors (the test build)" ON)
option(RAMO_ALLOC_CHECK "Define EIGEN_RUNTIME_NO_MALLOC so core can forbid Eigen heap use at run time" OFF)
option(RAMO_BUILD_TOOLS "Build the config loaders, firmware, host-sim and the ramo CLI (needs yaml-cpp, urdfdom, CLI11, nlohmann-json)" ON)
option(RAMO_BUILD_FIRMWARE "Build the config loaders and ramo-firmware without the host tools (the aarch64 cross build; needs yaml-cpp, urdfdom, tinyxml2 for the target)" OFF)
option(RAMO_BUILD_TESTS "Build the tests" ON)
option(RAMO_BUILD_BENCHMARKS "Build the Google Benchmark targets (need orocos-kdl, nanoflann)" ON)
option(RAMO_FUZZ "Build the libFuzzer targets (clang only) and run each briefly as a test" OFF)
option(RAMO_ORACLES "Build the oracle tests and anchors against orocos-kdl / nanoflann" ON)
set(RAMO_MARCH "" CACHE STRING "Value for -march= on the release build (e.g. x86-64-v3 for the industrial PC); empty = compiler default")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(RamoCompileOptions)
include(RamoCheckListedSources)  # a .cpp or test fragment in no list is refused at configure

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(ccd REQUIRED)

add_subdirectory(core)
add_subdirectory(hal)
if(RAMO_BUILD_TOOLS OR RAMO_BUILD_TESTS)
  add_subdirectory(host-sim/alloc_count)  # the counting allocator of the alloc tests and `ramo bench`
endif()
if(RAMO_BUILD_TOOLS OR RAMO_BUILD_FIRMWARE)
  add_subdirectory(config)
  add_subdirectory(firmware)
  add_subdirectory(host-sim/plant)  # the simulated plant and session replay (not in ramo-firmware)
endif()
if(RAMO_BUILD_TOOLS)
  add_subdirectory(host-sim)
endif()

if(RAMO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(RAMO_BUILD_TOOLS OR RAMO_BUILD_FIRMWARE)
  add_subdirectory(examples)  # needs the config loaders; after enable_testing() (its test)
endif()
