ramo_add_test(test_alloc_qp SOURCES ${CMAKE_CURRENT_LIST_DIR}/alloc_qp_test.cpp LIBS ramo::core ramo_alloc_guard LABELS alloc)
target_include_directories(test_alloc_qp PRIVATE ${PROJECT_SOURCE_DIR}/tests)
