ramo_add_benchmark(bench_controller_adversarial SOURCES ${CMAKE_CURRENT_LIST_DIR}/controller_adversarial_bench.cpp
  LIBS ramo::core ramo::learn)
