# host-sim — the plant and the `ramo` host CLI. Each sub-command is one cli/cmd_*.cpp
# that registers itself (see cli/commands.hpp).
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(report)
include(${CMAKE_CURRENT_SOURCE_DIR}/sim/sim.cmake)

file(GLOB RAMO_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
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
