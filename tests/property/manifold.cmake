ramo_add_test(test_manifold_property SOURCES ${CMAKE_CURRENT_LIST_DIR}/manifold_goal_pose_test.cpp
  LIBS ramo::core LABELS property)
