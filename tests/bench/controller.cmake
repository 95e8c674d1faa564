ramo_add_benchmark(bench_controller SOURCES ${CMAKE_CURRENT_LIST_DIR}/controller_bench.cpp LIBS ramo::core ramo::learn)
