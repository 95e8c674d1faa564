# The report page of `ramo sim` (host-sim/report, docs/report.md).
#   test_report_write  writeReport(): embedding, escaping, parse-back, I/O errors
#   test_report_page   the page in headless Chromium (WebGL canvas drawn, plots, slider, no
#                      console errors; screenshots in <build>/tests/contract/report_page/);
#                      SKIPs (exit 77, reason printed) without chromium or node/npm
if(TARGET ramo_report)
  find_package(nlohmann_json 3 REQUIRED)
  get_target_property(_report_built ramo_report RAMO_REPORT_TEMPLATE_BUILT)
  get_target_property(_report_modules ramo_report RAMO_REPORT_NODE_MODULES)
  get_target_property(_report_reason ramo_report RAMO_REPORT_SKIP_REASON)
  if(_report_built)
    set(_report_expect 1)
  else()
    set(_report_expect 0)
  endif()

  ramo_add_test(test_report_write SOURCES ${CMAKE_CURRENT_LIST_DIR}/report_write_test.cpp
                LIBS ramo::report nlohmann_json::nlohmann_json LABELS contract report)
  target_compile_definitions(test_report_write PRIVATE RAMO_EXPECT_REPORT_TEMPLATE=${_report_expect})

  add_executable(report_embed_tool ${CMAKE_CURRENT_LIST_DIR}/report_embed_tool.cpp)
  target_link_libraries(report_embed_tool PRIVATE ramo::report ramo::options)
  set_property(GLOBAL APPEND PROPERTY RAMO_TESTS_contract report_embed_tool)

  if(_report_built)
    add_test(NAME test_report_page
             COMMAND ${RAMO_NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/host-sim/report/test/page_test.mjs
                     --embed-tool $<TARGET_FILE:report_embed_tool> --modules ${_report_modules}
                     --out-dir ${CMAKE_CURRENT_BINARY_DIR}/report_page)
  else()
    add_test(NAME test_report_page
             COMMAND sh -c "echo 'SKIP: the report page template was not built: ${_report_reason}'; exit 77")
  endif()
  set_tests_properties(test_report_page PROPERTIES SKIP_RETURN_CODE 77 LABELS "contract;report" TIMEOUT 300)
endif()

# The page of a real simulator run: `ramo sim` on scenario A (the obstacle crossing) writes
# report.html, then the same headless-Chromium checks run on it (screenshots in
# <build>/tests/contract/report_sim_A/).
if(TARGET ramo_report AND TARGET ramo AND RAMO_BUILD_TOOLS)
  add_test(NAME report_sim_A_run
           COMMAND ramo sim ${PROJECT_SOURCE_DIR}/config/scenarios/A_gripper_cylinder_obstacle.yaml
                   --out ${CMAKE_CURRENT_BINARY_DIR}/report_sim_A/out --quiet)
  set_tests_properties(report_sim_A_run PROPERTIES LABELS "contract;report" FIXTURES_SETUP sim_A_report)
  if(_report_built)
    add_test(NAME test_report_page_sim_A
             COMMAND ${RAMO_NODE_EXECUTABLE} ${PROJECT_SOURCE_DIR}/host-sim/report/test/page_test.mjs
                     --html ${CMAKE_CURRENT_BINARY_DIR}/report_sim_A/out/report.html --modules ${_report_modules}
                     --out-dir ${CMAKE_CURRENT_BINARY_DIR}/report_sim_A)
  else()
    add_test(NAME test_report_page_sim_A
             COMMAND sh -c "echo 'SKIP: the report page template was not built: ${_report_reason}'; exit 77")
  endif()
  set_tests_properties(test_report_page_sim_A PROPERTIES SKIP_RETURN_CODE 77 LABELS "contract;report" TIMEOUT 300
                       FIXTURES_REQUIRED sim_A_report)
endif()
