# ramo::plant — the simulated world around the firmware (issue 20): SimPlant (simulated
# drives on virtual buses) and the session replay with its golden comparison. Used by
# host-sim (ramo::sim, the `ramo` CLI) and the tests; built wherever ramo_firmware is (also
# the aarch64 cross build, whose replay tests run under qemu), never linked into
# ramo-firmware (tests/contract/firmware_symbols.cmake checks its symbols).
find_package(ZLIB REQUIRED)
set(RAMO_PLANT_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/session_replay.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sim_plant.cpp)
add_library(ramo_plant ${RAMO_PLANT_SOURCES})
add_library(ramo::plant ALIAS ramo_plant)
target_include_directories(ramo_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ramo_plant PUBLIC ramo::firmware ramo::hal ramo::config PRIVATE ramo::options)
