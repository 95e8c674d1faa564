ramo_add_test(test_manifold SOURCES ${CMAKE_CURRENT_LIST_DIR}/manifold_test.cpp LIBS ramo::core LABELS unit)
if(RAMO_BUILD_TOOLS)
  ramo_add_test(test_task_manifold_loader SOURCES ${CMAKE_CURRENT_LIST_DIR}/task_manifold_loader_test.cpp
    LIBS ramo::config LABELS unit)
  # The CLI: good tasks print JSON (exit 0); a bad task or count exits 2.
  add_test(NAME test_cli_manifold_gripper COMMAND ramo manifold ${PROJECT_SOURCE_DIR}/config/tasks/gripper_cylinder.yaml --samples 5 --tool-dofs 3)
  add_test(NAME test_cli_manifold_suction COMMAND ramo manifold ${PROJECT_SOURCE_DIR}/config/tasks/suction_sphere.yaml --samples 5 --tool-dofs 1)
  set_tests_properties(test_cli_manifold_gripper test_cli_manifold_suction PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "^\\[\\{\"chi\":\\[")
  add_test(NAME test_cli_manifold_bad_count COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo>
    "-DARGS=manifold;${PROJECT_SOURCE_DIR}/config/tasks/suction_sphere.yaml;--samples;5;--tool-dofs;3"
    -DEXPECT_RC=2 -P ${PROJECT_SOURCE_DIR}/tests/support/expect_exit_code.cmake)
  set_tests_properties(test_cli_manifold_bad_count PROPERTIES LABELS unit)
endif()
