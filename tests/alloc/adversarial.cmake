ramo_add_test(test_alloc_adversarial SOURCES ${CMAKE_CURRENT_LIST_DIR}/alloc_adversarial_test.cpp
  LIBS ramo::core ramo::learn ramo_alloc_guard LABELS alloc)
