ramo_add_test(test_safe_stop_property SOURCES ${CMAKE_CURRENT_LIST_DIR}/safe_stop_property_test.cpp LIBS ramo::core
  LABELS property)
