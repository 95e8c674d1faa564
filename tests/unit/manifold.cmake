ramo_add_test(test_manifold SOURCES ${CMAKE_CURRENT_LIST_DIR}/manifold_test.cpp LIBS ramo::core LABELS unit)
