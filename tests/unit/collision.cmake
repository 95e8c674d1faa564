# Collision (issue 6): hulls, point-cloud index and its hand-off, convex obstacles.
ramo_add_test(test_collision_cloud SOURCES ${CMAKE_CURRENT_LIST_DIR}/collision/cloud_index_test.cpp LIBS ramo::core LABELS unit)
ramo_add_test(test_collision_convex SOURCES ${CMAKE_CURRENT_LIST_DIR}/collision/convex_test.cpp LIBS ramo::core LABELS unit)
ramo_add_test(test_collision_hull SOURCES ${CMAKE_CURRENT_LIST_DIR}/collision/hull_test.cpp LIBS ramo::core LABELS unit
  NO_PCH)  # NO_PCH: tests/CMakeLists.txt
# The hand-off stress test needs a second thread. Under qemu-aarch64 user mode on this
# host even a trivial std::thread never runs (checked: create + join hangs), so the cross
# build does not register it; run it natively on the target and under the tsan preset.
if(NOT CMAKE_CROSSCOMPILING)
  find_package(Threads REQUIRED)
  ramo_add_test(test_collision_exchange SOURCES ${CMAKE_CURRENT_LIST_DIR}/collision/exchange_stress_test.cpp
    LIBS ramo::core Threads::Threads LABELS unit)
endif()
if(RAMO_BUILD_TOOLS)
  # The link-hull spheres of config/robots/*.spheres.yaml cover the ground-truth capsules.
  ramo_add_test(test_link_spheres SOURCES ${CMAKE_CURRENT_LIST_DIR}/collision/link_spheres_test.cpp LIBS yaml-cpp LABELS unit)
  ramo_add_test(test_pcd_reader SOURCES ${CMAKE_CURRENT_LIST_DIR}/collision/pcd_reader_test.cpp LIBS ramo::config LABELS unit)
endif()
if(RAMO_BUILD_TOOLS)
  # The CLI on the shipped cloud: exact JSON keys, exit 2 for a file that is not PCD.
  add_test(NAME cli_cloud COMMAND ramo cloud ${PROJECT_SOURCE_DIR}/config/clouds/bin_clutter.pcd --nearest 0,-0.05,0.2)
  set_tests_properties(cli_cloud PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "^\\{\"points\":36080,\"skipped\":13072,\"min\":\\[[-0-9.e,]+\\],\"max\":\\[[-0-9.e,]+\\],\"nearest\":\\[[-0-9.e,]+\\],\"distance\":0\\.0805")
  add_test(NAME cli_cloud_not_pcd COMMAND ramo cloud ${PROJECT_SOURCE_DIR}/config/robots/panda.urdf)
  set_tests_properties(cli_cloud_not_pcd PROPERTIES LABELS unit WILL_FAIL ON)
endif()
