if(RAMO_BUILD_TOOLS)
  ramo_add_test(test_oracle_kinematics SOURCES ${CMAKE_CURRENT_LIST_DIR}/kinematics_kdl_test.cpp
    LIBS ramo::config ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES} LABELS oracle)
  target_include_directories(test_oracle_kinematics SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
endif()
