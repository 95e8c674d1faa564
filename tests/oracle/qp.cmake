ramo_add_test(test_oracle_qp SOURCES ${CMAKE_CURRENT_LIST_DIR}/qp_oracle_test.cpp LIBS ramo::core LABELS oracle)
target_include_directories(test_oracle_qp PRIVATE ${PROJECT_SOURCE_DIR}/tests)
