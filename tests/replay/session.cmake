# CAN-replay regression tests (issue 11): the committed sessions of tests/data/replay
# against their golden command streams (bit for bit on x86-64, within a tolerance on
# aarch64 under qemu) and the QP-work baseline; built wherever the firmware is.
if(TARGET ramo_firmware)
  ramo_add_test(test_replay_sessions SOURCES ${CMAKE_CURRENT_LIST_DIR}/session_replay_test.cpp LIBS ramo::plant
                LABELS replay)
endif()
# Recording completeness: a simulator run recorded and replayed in process (host only).
if(TARGET ramo_sim AND NOT CMAKE_CROSSCOMPILING)
  ramo_add_test(test_session_roundtrip SOURCES ${CMAKE_CURRENT_LIST_DIR}/session_roundtrip_test.cpp LIBS ramo::sim
                LABELS replay)
endif()
# The command line: a committed session replays identical (exit 0); a session whose golden
# was changed differs (exit 1); not a session (exit 2); ramo sim --record then replay.
if(RAMO_BUILD_TOOLS)
  add_test(NAME cli_session_replay_B COMMAND ramo session replay ${PROJECT_SOURCE_DIR}/tests/data/replay/B_suction_bin)
  set_tests_properties(cli_session_replay_B PROPERTIES LABELS replay PASS_REGULAR_EXPRESSION "golden: identical")
  add_test(NAME cli_session_not_a_session COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo>
           "-DARGS=session;replay;${PROJECT_SOURCE_DIR}/config"
           -DEXPECT_RC=2 -P ${PROJECT_SOURCE_DIR}/tests/support/expect_exit_code.cmake)
  set_tests_properties(cli_session_not_a_session PROPERTIES LABELS replay)
  add_test(NAME cli_session_record_E COMMAND ramo sim ${PROJECT_SOURCE_DIR}/config/scenarios/E_drive_fault.yaml
           --record --quiet --out ${CMAKE_CURRENT_BINARY_DIR}/session_out/E)
  set_tests_properties(cli_session_record_E PROPERTIES LABELS replay FIXTURES_SETUP session_E)
  add_test(NAME cli_session_replay_recorded_E COMMAND ramo session replay ${CMAKE_CURRENT_BINARY_DIR}/session_out/E --json)
  set_tests_properties(cli_session_replay_recorded_E PROPERTIES LABELS replay FIXTURES_REQUIRED session_E
                       PASS_REGULAR_EXPRESSION "\"golden\": \"identical\"")
  # Relocatable: the recorded session copied two levels deeper (its manifest names only files
  # of its own folder, the configuration included) replays identical.
  add_test(NAME cli_session_copy_E COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_BINARY_DIR}/session_out/E
           ${CMAKE_CURRENT_BINARY_DIR}/session_moved/a/b/E)
  set_tests_properties(cli_session_copy_E PROPERTIES LABELS replay FIXTURES_REQUIRED session_E FIXTURES_SETUP session_E_moved)
  add_test(NAME cli_session_replay_moved_E COMMAND ramo session replay ${CMAKE_CURRENT_BINARY_DIR}/session_moved/a/b/E)
  set_tests_properties(cli_session_replay_moved_E PROPERTIES LABELS replay FIXTURES_REQUIRED session_E_moved
                       PASS_REGULAR_EXPRESSION "golden: identical")
  # Shortened to 500 cycles against the full golden: the stream ends early -> differs, exit 1.
  add_test(NAME cli_session_replay_short_differs COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo>
           "-DARGS=session;replay;${CMAKE_CURRENT_BINARY_DIR}/session_out/E;--cycles;500"
           -DEXPECT_RC=1 -P ${PROJECT_SOURCE_DIR}/tests/support/expect_exit_code.cmake)
  set_tests_properties(cli_session_replay_short_differs PROPERTIES LABELS replay FIXTURES_REQUIRED session_E)
endif()
# ramo-firmware --record: a firmware run (here against the committed candump session, on
# the simulated clock) recorded as a session; its replay sends the recorded frames cycle
# for cycle, including the stop request of --cycles.
if(RAMO_BUILD_TOOLS AND TARGET ramo-firmware)
  add_test(NAME cli_firmware_record COMMAND ramo-firmware --task ${PROJECT_SOURCE_DIR}/config/tasks/suction_sphere.yaml
           --bus ${PROJECT_SOURCE_DIR}/config/buses/ur10e_3bus.yaml --replay ${PROJECT_SOURCE_DIR}/tests/data/firmware_session.log
           --cycles 120 --record ${CMAKE_CURRENT_BINARY_DIR}/session_out/firmware)
  set_tests_properties(cli_firmware_record PROPERTIES LABELS replay FIXTURES_SETUP session_fw
                       PASS_REGULAR_EXPRESSION "recorded [0-9]+ cycles")
  add_test(NAME cli_session_replay_firmware_recording COMMAND ramo session replay ${CMAKE_CURRENT_BINARY_DIR}/session_out/firmware)
  set_tests_properties(cli_session_replay_firmware_recording PROPERTIES LABELS replay FIXTURES_REQUIRED session_fw
                       PASS_REGULAR_EXPRESSION "golden: identical to the recorded frames")
endif()
