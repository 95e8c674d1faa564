# Point-cloud index and convex distances against nanoflann / closed forms (issue 6).
find_package(nanoflann REQUIRED)
ramo_add_benchmark(bench_collision SOURCES ${CMAKE_CURRENT_LIST_DIR}/collision_bench.cpp LIBS ramo::core nanoflann::nanoflann)
