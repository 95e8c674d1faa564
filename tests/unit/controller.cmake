ramo_add_test(test_controller_parts SOURCES ${CMAKE_CURRENT_LIST_DIR}/controller_parts_test.cpp LIBS ramo::core LABELS unit)
ramo_add_test(test_controller SOURCES ${CMAKE_CURRENT_LIST_DIR}/controller_test.cpp LIBS ramo::core ramo::learn LABELS unit)
if(RAMO_BUILD_TOOLS)
  ramo_add_test(test_task_loader SOURCES ${CMAKE_CURRENT_LIST_DIR}/task_loader_test.cpp LIBS ramo::config LABELS unit)
  # GCC 12 with ASan reports a false -Wmaybe-uninitialized inside libstdc++'s std::regex.
  target_compile_options(test_task_loader PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
