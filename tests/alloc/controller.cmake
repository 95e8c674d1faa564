ramo_add_test(test_alloc_controller SOURCES ${CMAKE_CURRENT_LIST_DIR}/alloc_controller_test.cpp
  LIBS ramo::core ramo::learn ramo_alloc_guard LABELS alloc)
