# host-sim — the plant and the `ramo` host CLI. Each sub-command is one cli/cmd_*.cpp
# that registers itself (see cli/commands.hpp).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(report)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim/sim.cmake)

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
