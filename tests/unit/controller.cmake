ramo_add_test(test_controller_parts SOURCES ${CMAKE_CURRENT_LIST_DIR}/controller_parts_test.cpp LIBS ramo::core LABELS unit)
ramo_add_test(test_controller SOURCES ${CMAKE_CURRENT_LIST_DIR}/controller_test.cpp LIBS ramo::core ramo::learn LABELS unit)
