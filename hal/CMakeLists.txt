# ramo::hal — CAN frame, CanBus transports, CiA 402 drives, skin codec (issue 8).
file(GLOB_RECURSE RAMO_HAL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(RAMO_HAL_SOURCES)
  add_library(ramo_hal ${RAMO_HAL_SOURCES})
  add_library(ramo::hal ALIAS ramo_hal)
  target_include_directories(ramo_hal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(ramo_hal PUBLIC ramo::core PRIVATE ramo::options)
endif()
