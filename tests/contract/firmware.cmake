# ramo-firmware --replay on a real recorded session (issue 9): tests/data/firmware_session.log,
# written by tests/replay/record_firmware_session.cpp (the simulated plant recorded through
# the HAL's RecordingBus: enable sequence, Ready, ~170 cycles of approach). The firmware
# replays only what it received (skip_tx_lines), on the simulated clock. Runs under
# qemu-aarch64 in the cross build (CMAKE_CROSSCOMPILING_EMULATOR).
if(TARGET ramo-firmware)
  set(_ramo_fw_args --task ${PROJECT_SOURCE_DIR}/config/tasks/suction_sphere.yaml
                    --bus ${PROJECT_SOURCE_DIR}/config/buses/ur10e_3bus.yaml
                    --replay ${PROJECT_SOURCE_DIR}/tests/data/firmware_session.log)
  string(REPLACE ";" "|" _ramo_fw_args "${_ramo_fw_args}")
  # --cycles 120 (inside the log): enable, Approach, motion, then a clean stop: exit 0.
  add_test(NAME cli_firmware_replay_session
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo-firmware> "-DEMULATOR=${RAMO_TEST_EMULATOR}"
            "-DARGS=${_ramo_fw_args}|--cycles|120" -DEXPECT_RC=0
            "-DEXPECT=ramo-firmware: cycle [0-9]+: enable\n|ramo-firmware: cycle [0-9]+: ready\n|ramo-firmware: cycle [0-9]+: approach\n|ramo-firmware: cycle 121: safe_stop\n|ramo-firmware: cycle [0-9]+: stopped\n|safe stop reason: stop signal\n|cycles [0-9]+, overruns"
            "-DFORBID=safe stop reason: [^s]|WARNING|NON-REAL-TIME" -DMIN_APPROACH_CYCLES=90 -DMIN_DISPLACEMENT=0.003
            -P ${PROJECT_SOURCE_DIR}/tests/support/firmware_replay_cli.cmake)
  # Without --cycles the log runs out: the drives fall silent -> heartbeat/PDO loss ->
  # safe stop from motion, exit 1.
  add_test(NAME cli_firmware_replay_session_log_ends
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo-firmware> "-DEMULATOR=${RAMO_TEST_EMULATOR}"
            "-DARGS=${_ramo_fw_args}" -DEXPECT_RC=1
            "-DEXPECT=ramo-firmware: cycle [0-9]+: approach\n|ramo-firmware: cycle [0-9]+: safe_stop\n|ramo-firmware: cycle [0-9]+: stopped\n|safe stop reason: heartbeat/PDO loss\n"
            "-DFORBID=safe stop reason: stop signal" -DMIN_APPROACH_CYCLES=150 -DMIN_DISPLACEMENT=0.005
            -P ${PROJECT_SOURCE_DIR}/tests/support/firmware_replay_cli.cmake)
  set_tests_properties(cli_firmware_replay_session cli_firmware_replay_session_log_ends PROPERTIES LABELS contract)
endif()
