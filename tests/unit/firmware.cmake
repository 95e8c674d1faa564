# Firmware application (issue 9): supervisor, cycle executor, fault paths on simulated drives.
if(RAMO_BUILD_TOOLS)
  ramo_add_test(test_firmware SOURCES ${CMAKE_CURRENT_LIST_DIR}/firmware_test.cpp LIBS ramo::firmware LABELS unit)
  target_include_directories(test_firmware PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  add_test(NAME cli_firmware_bad_args COMMAND ramo-firmware --bogus)
  set_tests_properties(cli_firmware_bad_args PROPERTIES LABELS unit WILL_FAIL ON)
endif()
