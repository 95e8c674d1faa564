# HAL decode timing (issue 8).
ramo_add_benchmark(bench_hal SOURCES ${CMAKE_CURRENT_LIST_DIR}/hal_bench.cpp LIBS ramo::hal)
target_include_directories(bench_hal PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
