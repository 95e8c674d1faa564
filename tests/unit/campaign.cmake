# Campaigns (issue 17, docs/campaign-format.md): the file reader, draws, determinism over
# --jobs, and a 20-run mini-campaign per use case with the shipped thresholds. The campaign
# tests count outcomes (deterministic), never time. Release builds only: under the
# sanitizers a run is ~20x slower and the same code is covered by test_campaign.
if(RAMO_BUILD_TOOLS)
  ramo_add_test(test_campaign SOURCES ${CMAKE_CURRENT_LIST_DIR}/campaign_test.cpp LIBS ramo::sim LABELS unit sim)
  set_tests_properties(test_campaign PROPERTIES TIMEOUT 600)
  if(NOT RAMO_SANITIZED AND NOT RAMO_ALLOC_CHECK)
    # 20 runs cannot resolve the files' 200-run thresholds (one run is 5 %): the smoke runs
    # allow one miss in 20 (-> 0.9 met) and keep "no contact" at the file's value (0.99 of 20:
    # none). The 200-run figures are the acceptance (closing notes).
    foreach(_c A_crossing B_bin_shifted B_reach_any_link C_object_moves D_blocker_leaves E_faults)
      add_test(NAME campaign_${_c}
               COMMAND ramo campaign ${PROJECT_SOURCE_DIR}/config/campaigns/${_c}.yaml --runs 20 --jobs 2 --quiet
                       --threshold expected_met=0.9 --out ${CMAKE_CURRENT_BINARY_DIR}/campaign_out/${_c})
      set_tests_properties(campaign_${_c} PROPERTIES LABELS "unit;sim;campaign" TIMEOUT 900)
    endforeach()
    # The Panda's B (Suction7Dims) and A (Gripper7Dims, docs/panda.md), where ramo::core
    # compiles those deployments: 20 runs each, outcome counts only (no contact of the tool
    # and, through `expected`, of the arm), the thresholds relaxed as above.
    if(RAMO_CONTROLLER_GRIPPER7)
      add_test(NAME campaign_A_panda_crossing
               COMMAND ramo campaign ${PROJECT_SOURCE_DIR}/config/campaigns/A_panda_crossing.yaml --runs 20 --jobs 2
                       --quiet --threshold expected_met=0.9
                       --out ${CMAKE_CURRENT_BINARY_DIR}/campaign_out/A_panda_crossing)
      set_tests_properties(campaign_A_panda_crossing PROPERTIES LABELS "unit;sim;campaign" TIMEOUT 900)
    endif()
    if(RAMO_CONTROLLER_SUCTION7)
      add_test(NAME campaign_B_panda_bin_shifted
               COMMAND ramo campaign ${PROJECT_SOURCE_DIR}/config/campaigns/B_panda_bin_shifted.yaml --runs 20 --jobs 2
                       --quiet --threshold expected_met=0.9 --out ${CMAKE_CURRENT_BINARY_DIR}/campaign_out/B_panda_bin_shifted)
      set_tests_properties(campaign_B_panda_bin_shifted PROPERTIES LABELS "unit;sim;campaign" TIMEOUT 900)
    endif()
    # A campaign whose threshold cannot be met exits 1 and says which threshold.
    add_test(NAME campaign_threshold_unmet COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo>
             "-DARGS=campaign;${PROJECT_SOURCE_DIR}/tests/data/campaign_unmet.yaml;--quiet;--jobs;2;--out;${CMAKE_CURRENT_BINARY_DIR}/campaign_out/unmet"
             -DEXPECT_RC=1 -P ${PROJECT_SOURCE_DIR}/tests/support/expect_exit_code.cmake)
    set_tests_properties(campaign_threshold_unmet PROPERTIES LABELS "unit;sim;campaign"
                         PASS_REGULAR_EXPRESSION "threshold not met: goal_reached: 0 of 2 runs")
    add_test(NAME campaign_bad_file COMMAND ${CMAKE_COMMAND} -DCMD=$<TARGET_FILE:ramo>
             "-DARGS=campaign;${PROJECT_SOURCE_DIR}/config/scenarios/A0_gripper_cylinder.yaml;--quiet"
             -DEXPECT_RC=2 -P ${PROJECT_SOURCE_DIR}/tests/support/expect_exit_code.cmake)
    set_tests_properties(campaign_bad_file PROPERTIES LABELS "unit;sim;campaign")
  endif()
endif()
