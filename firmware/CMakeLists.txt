# ramo-firmware — supervisor, cycle executor, perception hand-off (issue 9). The simulated
# plant and the session replay live in host-sim/plant (ramo::plant), not here.
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)  # recorded sessions are gzip files (session.hpp)
set(RAMO_FIRMWARE_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/application.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/clock.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/cycle_stats.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/perception_udp.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/rt_setup.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/self_filter.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/session_record.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/signals.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/supervisor.cpp)
add_library(ramo_firmware ${RAMO_FIRMWARE_SOURCES})
add_library(ramo::firmware ALIAS ramo_firmware)
target_include_directories(ramo_firmware PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ramo_firmware PUBLIC ramo::core ramo::hal ramo::config Threads::Threads PRIVATE ramo::config_yaml ZLIB::ZLIB ramo::options)  # config_yaml: session_record.cpp

add_executable(ramo-firmware ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(ramo-firmware PRIVATE ramo::firmware ramo::options)
