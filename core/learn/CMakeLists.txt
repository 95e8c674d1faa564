# ramo::learn — offline PPCA fit of demonstrations (allocates; not on the real-time path).
set(RAMO_LEARN_SOURCES
  ${CMAKE_CURRENT_SOURCE_DIR}/src/demonstration.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/src/ppca.cpp)
if(RAMO_LEARN_SOURCES)
  add_library(ramo_learn ${RAMO_LEARN_SOURCES})
  add_library(ramo::learn ALIAS ramo_learn)
  target_include_directories(ramo_learn PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(ramo_learn PUBLIC ramo::core PRIVATE ramo::options)
endif()
