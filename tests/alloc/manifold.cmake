ramo_add_test(test_alloc_manifold SOURCES ${CMAKE_CURRENT_LIST_DIR}/manifold_alloc_test.cpp
  LIBS ramo::core ramo_alloc_guard LABELS alloc)
