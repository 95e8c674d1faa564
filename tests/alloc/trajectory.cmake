ramo_add_test(test_alloc_trajectory SOURCES ${CMAKE_CURRENT_LIST_DIR}/trajectory_alloc_test.cpp
  LIBS ramo::core ramo_alloc_guard LABELS alloc)
