if(RAMO_BUILD_TOOLS)
  ramo_add_benchmark(bench_kinematics SOURCES ${CMAKE_CURRENT_LIST_DIR}/kinematics_bench.cpp
    LIBS ramo::config ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES})
  target_include_directories(bench_kinematics SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
endif()
