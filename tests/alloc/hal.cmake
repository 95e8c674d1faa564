# HAL: send, receive and decode allocate nothing (issue 8).
ramo_add_test(test_alloc_hal SOURCES ${CMAKE_CURRENT_LIST_DIR}/alloc_hal_test.cpp LIBS ramo::hal ramo_alloc_guard LABELS alloc)
target_include_directories(test_alloc_hal PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
