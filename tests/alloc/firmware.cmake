# The firmware cycle allocates nothing after start-up (issue 9).
if(TARGET ramo_firmware)
  ramo_add_test(test_alloc_firmware SOURCES ${CMAKE_CURRENT_LIST_DIR}/alloc_firmware_test.cpp
    LIBS ramo::firmware ramo::plant ramo_alloc_guard LABELS alloc)
  target_include_directories(test_alloc_firmware PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
endif()
