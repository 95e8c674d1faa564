# With the config loaders (every preset that builds the firmware), the second test loads the
# shipped UR10e link hull; a core-only build runs the first.
if(TARGET ramo::config)
  ramo_add_test(test_alloc_controller SOURCES ${CMAKE_CURRENT_LIST_DIR}/alloc_controller_test.cpp
    LIBS ramo::core ramo::learn ramo::config ramo_alloc_guard LABELS alloc)
  target_compile_definitions(test_alloc_controller PRIVATE RAMO_ALLOC_WITH_CONFIG=1)
else()
  ramo_add_test(test_alloc_controller SOURCES ${CMAKE_CURRENT_LIST_DIR}/alloc_controller_test.cpp
    LIBS ramo::core ramo::learn ramo_alloc_guard LABELS alloc)
endif()
