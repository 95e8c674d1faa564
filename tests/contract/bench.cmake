# `ramo bench` (issue 11, docs/bench.md) on a real session of scenario B (the shipped 5 000-
# point cloud, recorded by the first test through the default-session path --scenario; the
# 50 000-point default is the manual run, it takes longer to record):
#   cli_bench_short_json    --short --json: every key of the issue's shape, ordered
#                           percentiles, QP iterations, 0 allocations, slowest.json written
#   cli_bench_passes        --passes 2 on the same session: twice the cycles, passes identical
#   cli_bench_rerun         --rerun slowest.json: the saved cycle alone, the same QP work
#   cli_bench_bad_*         a missing session, a bad slowest.json, a cycle beyond the session: exit 2
# Under sanitizers the timed part is cut to 3 000 cycles.
if(TARGET ramo)
  set(_bench_out ${CMAKE_CURRENT_BINARY_DIR}/bench)
  set(_bench_check ${PROJECT_SOURCE_DIR}/tests/support/bench_check.cmake)
  if(RAMO_SANITIZED)
    set(_bench_len "--cycles|3000")
    set(_bench_timeout 600)
  else()
    set(_bench_len "--short")
    set(_bench_timeout 120)
  endif()
  add_test(NAME cli_bench_short_json
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo> -DMODE=bench -DOUT=${_bench_out}
            "-DARGS=bench|${_bench_len}|--json|--no-rt|--out|${_bench_out}|--scenario|${PROJECT_SOURCE_DIR}/config/scenarios/B_suction_bin.yaml"
            -P ${_bench_check})
  add_test(NAME cli_bench_passes
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo> -DMODE=passes -DOUT=${_bench_out}
            "-DARGS=bench|${_bench_out}/session_B_suction_bin|--passes|2|--json|--no-rt|--out|${_bench_out}/passes"
            -P ${_bench_check})
  add_test(NAME cli_bench_rerun
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo> -DMODE=rerun -DOUT=${_bench_out}
            "-DARGS=bench|--rerun|${_bench_out}/slowest.json|--repeats|2|--json|--no-rt"
            -P ${_bench_check})
  set_tests_properties(cli_bench_short_json PROPERTIES FIXTURES_SETUP ramo_bench_session)
  set_tests_properties(cli_bench_passes cli_bench_rerun PROPERTIES FIXTURES_REQUIRED ramo_bench_session)
  if(RAMO_SANITIZED)
    set_tests_properties(cli_bench_passes PROPERTIES DISABLED TRUE)  # two full passes: too slow there
  endif()

  file(WRITE ${_bench_out}/bad.json "{\"session\": \"${_bench_out}/session_B_suction_bin\", \"cycle\": ")
  file(WRITE ${_bench_out}/beyond.json "{\"session\": \"${_bench_out}/session_B_suction_bin\", \"cycle\": 99999999}")
  add_test(NAME cli_bench_bad_session
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo> "-DARGS=bench;${_bench_out}/no_such_session" -DEXPECT_RC=2
            -P ${PROJECT_SOURCE_DIR}/tests/support/expect_exit_code.cmake)
  add_test(NAME cli_bench_bad_rerun_json
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo> "-DARGS=bench;--rerun;${_bench_out}/bad.json" -DEXPECT_RC=2
            -P ${PROJECT_SOURCE_DIR}/tests/support/expect_exit_code.cmake)
  add_test(NAME cli_bench_bad_rerun_cycle
    COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo> "-DARGS=bench;--rerun;${_bench_out}/beyond.json" -DEXPECT_RC=2
            -P ${PROJECT_SOURCE_DIR}/tests/support/expect_exit_code.cmake)
  set_tests_properties(cli_bench_bad_rerun_cycle PROPERTIES FIXTURES_REQUIRED ramo_bench_session)
  set_tests_properties(cli_bench_short_json cli_bench_passes cli_bench_rerun cli_bench_bad_session
                       cli_bench_bad_rerun_json cli_bench_bad_rerun_cycle
                       PROPERTIES LABELS "contract;bench" TIMEOUT ${_bench_timeout})
  set_property(GLOBAL APPEND PROPERTY RAMO_TESTS_contract ramo)
endif()
