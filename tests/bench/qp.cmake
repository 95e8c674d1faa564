ramo_add_benchmark(bench_qp SOURCES ${CMAKE_CURRENT_LIST_DIR}/qp_bench.cpp LIBS ramo::core)
target_include_directories(bench_qp PRIVATE ${PROJECT_SOURCE_DIR}/tests)
