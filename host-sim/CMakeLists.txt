# host-sim — the plant and the `ramo` host CLI. Each sub-command is one cli/cmd_*.cpp
# that registers itself (see cli/commands.hpp).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

# Unity builds of ramo_sim and the ramo CLI (issue 20), ON in the asan preset only (the
# release `ramo` that ships keeps one TU per file): each of their .cpp parses the same CLI11,
# nlohmann::json, yaml, Eigen and config headers and, under ASan+UBSan, instruments the same
# inline code again. Measured CPU seconds (user+sys, no ccache, asan -O1): ramo_sim's 8 TUs
# 161.6 -> 94.6 in 2 (simulator alone was 67.0); the CLI's 12 TUs 309.0 -> 115.3 in 2
# (cmd_bench 48.2, cmd_manifold 39.1 before; the two unity TUs 68.3 and 47.0).
# Two batches per target keep both cores of the CI machine busy. A name defined in two files'
# anonymous namespaces collides in a unity TU: give it one home (qp_json.hpp's kQpFile*).
# Tried and dropped (session 13) for the release CLI, which keeps one TU per file: a
# precompiled header (CLI11, nlohmann::json, Eigen, controller.hpp, deployment.hpp,
# simulator.hpp, iostream/filesystem/fstream/sstream) costs about 22 CPU s to build and did not
# make cmd_bench.cpp cheaper (23.0 -> 24.0 CPU s): at -O3 these TUs are back-end bound.
option(RAMO_HOST_SIM_UNITY "Compile ramo_sim and the ramo CLI as unity builds (two TUs each)" OFF)
add_subdirectory(report)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim/sim.cmake)
if(RAMO_HOST_SIM_UNITY)
  set_target_properties(ramo_sim PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 4)  # 8 files -> 2 TUs
endif()

set(RAMO_CLI_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_bench.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_campaign.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_cloud.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_fk.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_learn.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_manifold.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_qp.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_replay.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_session.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/cmd_sim.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/main.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/qp_json.cpp)
add_executable(ramo ${RAMO_CLI_SOURCES})
if(RAMO_HOST_SIM_UNITY)
  set_target_properties(ramo PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 6)  # 12 files -> 2 TUs
endif()
target_link_libraries(ramo PRIVATE ramo::core ramo::config ramo::sim ramo::report CLI11::CLI11 nlohmann_json::nlohmann_json ramo::options)
if(TARGET ramo_hal)
  target_link_libraries(ramo PRIVATE ramo::hal)
endif()
if(TARGET ramo_learn)
  target_link_libraries(ramo PRIVATE ramo::learn)
endif()
# `ramo bench` counts the allocations inside the timed cycles (host-sim/alloc_count): this
# gives the whole CLI the counting malloc, inert until bench's timed cycles.
target_link_libraries(ramo PRIVATE ramo::alloc_count)
