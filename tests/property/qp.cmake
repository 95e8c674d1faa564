ramo_add_test(test_property_qp SOURCES ${CMAKE_CURRENT_LIST_DIR}/qp_property_test.cpp LIBS ramo::core LABELS property)
target_include_directories(test_property_qp PRIVATE ${PROJECT_SOURCE_DIR}/tests)
ramo_test_reduced_work(test_property_qp)  # 2 000 of the 10 000 problems under asan / qemu
