# Firmware application (issue 9): supervisor, cycle executor, fault paths on simulated drives.
# Built wherever the firmware is (the host presets, and the aarch64 cross build with
# RAMO_BUILD_FIRMWARE=ON, where they run under qemu-aarch64). Tests that start threads stay
# host-only: std::thread hangs under qemu-user on the CI host.
if(TARGET ramo_firmware)
  ramo_add_test(test_firmware SOURCES ${CMAKE_CURRENT_LIST_DIR}/firmware_test.cpp LIBS ramo::firmware ramo::plant LABELS unit)
  target_include_directories(test_firmware PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
  ramo_test_reduced_work(test_firmware)  # FirmwareLimits: 2 of the 6 fault offsets under asan / qemu
  ramo_add_test(test_self_filter SOURCES ${CMAKE_CURRENT_LIST_DIR}/self_filter_test.cpp LIBS ramo::firmware LABELS unit)
  add_test(NAME cli_firmware_bad_args COMMAND ramo-firmware --bogus)
  set_tests_properties(cli_firmware_bad_args PROPERTIES LABELS unit WILL_FAIL ON)
endif()
if(TARGET ramo_firmware AND NOT CMAKE_CROSSCOMPILING)
  ramo_add_test(test_firmware_udp SOURCES ${CMAKE_CURRENT_LIST_DIR}/firmware_udp_test.cpp LIBS ramo::firmware LABELS unit)
endif()
if(TARGET ramo_firmware)
  # The command line end to end against an empty log (issue 19): a log with no frame for
  # any configured bus is refused at start-up (exit 2), and /dev/null, a device, is refused
  # before it is opened. (Before, both ran 50 cycles of "drive start-up".) In the cross
  # build through qemu (without it the shell ran the aarch64 binary as a script, exit 2 with
  # "Syntax error", which only the expected message told apart).
  add_test(NAME cli_firmware_replay_empty
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo-firmware> "-DEMULATOR=${RAMO_TEST_EMULATOR}"
            "-DARGS=--task;${PROJECT_SOURCE_DIR}/config/tasks/suction_sphere.yaml;--bus;${PROJECT_SOURCE_DIR}/config/buses/ur10e_3bus.yaml;--replay;/dev/null;--cycles;50"
            -DEXPECT_RC=2 -P ${PROJECT_SOURCE_DIR}/tests/support/expect_exit_code.cmake)
  set_tests_properties(cli_firmware_replay_empty PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "exit 2 as expected: .*/dev/null: candump log is a character device")
endif()
