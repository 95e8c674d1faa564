if(RAMO_BUILD_TOOLS)
  ramo_add_benchmark(bench_trajectory SOURCES ${CMAKE_CURRENT_LIST_DIR}/trajectory_bench.cpp
    LIBS ramo::config ramo::learn)
endif()
