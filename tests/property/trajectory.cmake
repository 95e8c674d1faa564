ramo_add_test(test_trajectory_fd SOURCES ${CMAKE_CURRENT_LIST_DIR}/trajectory_fd_test.cpp LIBS ramo::core LABELS property)
