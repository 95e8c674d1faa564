if(RAMO_BUILD_TOOLS)
  ramo_add_benchmark(bench_manifold SOURCES ${CMAKE_CURRENT_LIST_DIR}/manifold_bench.cpp LIBS ramo::config)
endif()
