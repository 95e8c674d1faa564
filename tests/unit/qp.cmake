ramo_add_test(test_qp SOURCES ${CMAKE_CURRENT_LIST_DIR}/qp_test.cpp LIBS ramo::core LABELS unit)
target_include_directories(test_qp PRIVATE ${PROJECT_SOURCE_DIR}/tests)
ramo_add_test(test_qp_builder SOURCES ${CMAKE_CURRENT_LIST_DIR}/qp_builder_test.cpp LIBS ramo::core LABELS unit)
target_include_directories(test_qp_builder PRIVATE ${PROJECT_SOURCE_DIR}/tests)
