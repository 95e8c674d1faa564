# ramo::hal — CAN frame, CanBus transports, CiA 402 drives, skin codec (issue 8).
set(RAMO_HAL_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/bus_load.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/can_frame.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/candump.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/candump_replay_bus.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/canopen.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/cia402.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/error_frame.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/recording_bus.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/sim_drive.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/skin.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/socketcan_bus.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/virtual_bus.cpp)
if(RAMO_HAL_SOURCES)
  add_library(ramo_hal ${RAMO_HAL_SOURCES})
  add_library(ramo::hal ALIAS ramo_hal)
  target_include_directories(ramo_hal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(ramo_hal PUBLIC ramo::core PRIVATE ramo::options)
endif()
