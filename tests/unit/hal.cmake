# HAL unit tests (issue 8). The tools-dependent ones (bus.yaml, the ramo CLI) need RAMO_BUILD_TOOLS.
ramo_add_test(test_hal_transport SOURCES ${CMAKE_CURRENT_LIST_DIR}/hal_transport_test.cpp LIBS ramo::hal LABELS unit)
ramo_add_test(test_hal_cia402 SOURCES ${CMAKE_CURRENT_LIST_DIR}/hal_cia402_test.cpp LIBS ramo::hal LABELS unit)
target_include_directories(test_hal_cia402 PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
ramo_add_test(test_hal_skin SOURCES ${CMAKE_CURRENT_LIST_DIR}/hal_skin_test.cpp LIBS ramo::hal LABELS unit)
if(RAMO_BUILD_TOOLS)
  ramo_add_test(test_hal_bus_config SOURCES ${CMAKE_CURRENT_LIST_DIR}/hal_bus_config_test.cpp LIBS ramo::config LABELS unit)
endif()
