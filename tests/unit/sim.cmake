# host-sim (issue 10): shipped scenarios meet their outcomes, determinism, scenario errors, skin frames.
if(RAMO_BUILD_TOOLS)
  ramo_add_test(test_sim SOURCES ${CMAKE_CURRENT_LIST_DIR}/sim_test.cpp LIBS ramo::sim LABELS unit sim)
  set_tests_properties(test_sim PROPERTIES TIMEOUT 1800)
  # The CLI end to end: exit 0 when the expectation is met, 2 for a bad file.
  add_test(NAME cli_sim_A0 COMMAND ramo sim ${PROJECT_SOURCE_DIR}/config/scenarios/A0_gripper_cylinder.yaml
           --out ${CMAKE_CURRENT_BINARY_DIR}/sim_out/cli_A0 --quiet)
  set_tests_properties(cli_sim_A0 PROPERTIES LABELS "unit;sim")
  # The Panda's scenarios (docs/panda.md), each where ramo::core compiles its deployment:
  # test name, scenario, the CMake option of Suction7Dims / Gripper7Dims.
  foreach(_p "B_panda;B_panda_suction_bin;RAMO_CONTROLLER_SUCTION7" "A0_panda;A0_panda_gripper_cylinder;RAMO_CONTROLLER_GRIPPER7"
             "A_panda;A_panda_gripper_cylinder_obstacle;RAMO_CONTROLLER_GRIPPER7")
    list(GET _p 0 _name)
    list(GET _p 1 _scenario)
    list(GET _p 2 _option)
    if(${_option})
      add_test(NAME cli_sim_${_name} COMMAND ramo sim ${PROJECT_SOURCE_DIR}/config/scenarios/${_scenario}.yaml
               --out ${CMAKE_CURRENT_BINARY_DIR}/sim_out/cli_${_name} --quiet)
      set_tests_properties(cli_sim_${_name} PROPERTIES LABELS "unit;sim")
    endif()
  endforeach()
  add_test(NAME cli_sim_bad_file COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo>
           "-DARGS=sim;${PROJECT_SOURCE_DIR}/config/tasks/suction_sphere.yaml;--quiet;--out;${CMAKE_CURRENT_BINARY_DIR}/sim_out/bad"
           -DEXPECT_RC=2 -P ${PROJECT_SOURCE_DIR}/tests/support/expect_exit_code.cmake)
  set_tests_properties(cli_sim_bad_file PROPERTIES LABELS "unit;sim")
endif()
if(RAMO_BUILD_TOOLS)
  add_test(NAME cli_sim_unmet COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo>
           "-DARGS=sim;${PROJECT_SOURCE_DIR}/tests/data/sim_unmet.yaml;--quiet;--out;${CMAKE_CURRENT_BINARY_DIR}/sim_out/unmet"
           -DEXPECT_RC=1 -P ${PROJECT_SOURCE_DIR}/tests/support/expect_exit_code.cmake)
  set_tests_properties(cli_sim_unmet PROPERTIES LABELS "unit;sim" PASS_REGULAR_EXPRESSION "expectation not met: outcome")
endif()
if(RAMO_BUILD_TOOLS AND NOT RAMO_SANITIZED)
  # A blocker that never leaves: held as blocked, then (blocked_timeout) the firmware's safe
  # stop with "approach blocked" (FirmwareOptions::blocked_timeout_s, docs/firmware.md).
  add_test(NAME cli_sim_blocked_timeout COMMAND ramo sim ${PROJECT_SOURCE_DIR}/tests/data/sim_blocked_timeout.yaml
           --out ${CMAKE_CURRENT_BINARY_DIR}/sim_out/blocked_timeout --quiet)
  set_tests_properties(cli_sim_blocked_timeout PROPERTIES LABELS "unit;sim")
  # C_object_moves run 88: the object pushed towards the robot puts the path beyond the
  # UR10e's shoulder singularity even with the tool tilted; held as "blocked: arm at a
  # singularity", then stopped (expected.hold_reason, docs/controller.md "Orientation yields
  # at a singularity"). Run 44 was held so until the orientation yielded; now it is reached.
  add_test(NAME cli_sim_blocked_singularity COMMAND ramo sim ${PROJECT_SOURCE_DIR}/tests/data/sim_blocked_singularity.yaml
           --out ${CMAKE_CURRENT_BINARY_DIR}/sim_out/blocked_singularity --quiet)
  set_tests_properties(cli_sim_blocked_singularity PROPERTIES LABELS "unit;sim")
  add_test(NAME cli_sim_singularity_yields COMMAND ramo sim ${PROJECT_SOURCE_DIR}/tests/data/sim_singularity_yields.yaml
           --out ${CMAKE_CURRENT_BINARY_DIR}/sim_out/singularity_yields --quiet)
  set_tests_properties(cli_sim_singularity_yields PROPERTIES LABELS "unit;sim")
  # The link hull (issue 18): A0 on its old wide table, whose corner lies where the upper arm
  # must pass (8.8 cm deep before the link hull); the arm goes round it to the goal, no link in
  # contact (tests/data/sim_arm_round_table.yaml).
  add_test(NAME cli_sim_arm_round_table COMMAND ramo sim ${PROJECT_SOURCE_DIR}/tests/data/sim_arm_round_table.yaml
           --out ${CMAKE_CURRENT_BINARY_DIR}/sim_out/arm_round_table --quiet)
  set_tests_properties(cli_sim_arm_round_table PROPERTIES LABELS "unit;sim")
  # The point cloud's age (session 9): a camera stall holds the approach ("point cloud
  # stale") and it resumes; a stall for good stops safely after hold_timeout.
  foreach(c hold stop)
    add_test(NAME cli_sim_camera_stall_${c} COMMAND ramo sim ${PROJECT_SOURCE_DIR}/tests/data/sim_camera_stall_${c}.yaml
             --out ${CMAKE_CURRENT_BINARY_DIR}/sim_out/camera_stall_${c} --quiet)
    set_tests_properties(cli_sim_camera_stall_${c} PROPERTIES LABELS "unit;sim")
  endforeach()
endif()
