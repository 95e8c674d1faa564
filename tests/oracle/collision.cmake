# The point-cloud index against nanoflann (issue 6).
find_package(nanoflann REQUIRED)
ramo_add_test(test_oracle_cloud_nanoflann SOURCES ${CMAKE_CURRENT_LIST_DIR}/cloud_nanoflann_test.cpp
  LIBS ramo::core nanoflann::nanoflann LABELS oracle)
