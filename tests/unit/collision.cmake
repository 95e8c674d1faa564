# Collision (issue 6): hulls, point-cloud index and its hand-off, convex obstacles.
ramo_add_test(test_collision_cloud SOURCES ${CMAKE_CURRENT_LIST_DIR}/collision/cloud_index_test.cpp LIBS ramo::core LABELS unit)
ramo_add_test(test_collision_convex SOURCES ${CMAKE_CURRENT_LIST_DIR}/collision/convex_test.cpp LIBS ramo::core LABELS unit)
ramo_add_test(test_collision_hull SOURCES ${CMAKE_CURRENT_LIST_DIR}/collision/hull_test.cpp LIBS ramo::core LABELS unit)
find_package(Threads REQUIRED)
ramo_add_test(test_collision_exchange SOURCES ${CMAKE_CURRENT_LIST_DIR}/collision/exchange_stress_test.cpp
  LIBS ramo::core Threads::Threads LABELS unit)
if(RAMO_BUILD_TOOLS)
  ramo_add_test(test_pcd_reader SOURCES ${CMAKE_CURRENT_LIST_DIR}/collision/pcd_reader_test.cpp LIBS ramo::config LABELS unit)
endif()
