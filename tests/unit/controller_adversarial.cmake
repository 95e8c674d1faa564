ramo_add_test(test_controller_adversarial SOURCES ${CMAKE_CURRENT_LIST_DIR}/controller_adversarial_test.cpp
  LIBS ramo::core ramo::learn LABELS unit)
