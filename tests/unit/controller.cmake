ramo_add_test(test_controller_parts SOURCES ${CMAKE_CURRENT_LIST_DIR}/controller_parts_test.cpp LIBS ramo::core LABELS unit)
ramo_add_test(test_controller_restart SOURCES ${CMAKE_CURRENT_LIST_DIR}/controller_restart_test.cpp LIBS ramo::core ramo::learn LABELS unit)
ramo_add_test(test_controller SOURCES ${CMAKE_CURRENT_LIST_DIR}/controller_test.cpp LIBS ramo::core ramo::learn LABELS unit)
ramo_test_reduced_work(test_controller)  # 25 of the 100 random starts under asan / qemu
if(RAMO_BUILD_TOOLS)
  ramo_add_test(test_task_loader SOURCES ${CMAKE_CURRENT_LIST_DIR}/task_loader_test.cpp ${CMAKE_CURRENT_LIST_DIR}/deployment_test.cpp LIBS ramo::config LABELS unit)
endif()
if(RAMO_BUILD_TOOLS AND RAMO_CONTROLLER_SUCTION7)
  # Controller<Suction7Dims> on the Panda's shipped task (docs/panda.md): only where ramo::core
  # compiles that deployment (the release preset).
  ramo_add_test(test_controller_panda SOURCES ${CMAKE_CURRENT_LIST_DIR}/controller_panda_test.cpp LIBS ramo::config LABELS unit)
endif()
