ramo_add_test(test_qp SOURCES ${CMAKE_CURRENT_LIST_DIR}/qp_test.cpp LIBS ramo::core LABELS unit)
target_include_directories(test_qp PRIVATE ${PROJECT_SOURCE_DIR}/tests)
ramo_test_reduced_work(test_qp)  # the crash start on 500 of the 2 000 problems under asan / qemu
ramo_add_test(test_qp_builder SOURCES ${CMAKE_CURRENT_LIST_DIR}/qp_builder_test.cpp LIBS ramo::core LABELS unit)
target_include_directories(test_qp_builder PRIVATE ${PROJECT_SOURCE_DIR}/tests)
if(RAMO_BUILD_TOOLS)
  # `ramo qp solve`: output format and exit codes (runs the CLI binary).
  find_package(nlohmann_json 3 REQUIRED)
  ramo_add_test(test_cli_qp SOURCES ${CMAKE_CURRENT_LIST_DIR}/qp_cli_test.cpp LIBS nlohmann_json::nlohmann_json LABELS unit)
  target_compile_definitions(test_cli_qp PRIVATE RAMO_CLI="$<TARGET_FILE:ramo>")
  add_dependencies(test_cli_qp ramo)
endif()
# Deterministic work counter (iteration totals on bench_qp's sequence vs. a committed baseline).
ramo_add_test(test_qp_work SOURCES ${CMAKE_CURRENT_LIST_DIR}/qp_work_test.cpp LIBS ramo::core LABELS unit qp)
target_include_directories(test_qp_work PRIVATE ${PROJECT_SOURCE_DIR}/tests)
