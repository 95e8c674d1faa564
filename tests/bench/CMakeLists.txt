# Google Benchmark targets (not tests: speed lives here). Fragments per area (*.cmake, listed below).
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)

# No test runs a benchmark, so they are not part of `all` (issue 20: `make test` built eight
# of them on every run): `make bench` builds the target ramo_benchmarks, which depends on
# every one, and runs them (scripts/run-benchmarks.sh).
add_custom_target(ramo_benchmarks)

# ramo_add_benchmark(name SOURCES ... LIBS ...)
function(ramo_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} EXCLUDE_FROM_ALL ${B_SOURCES})
  add_dependencies(ramo_benchmarks ${name})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark ramo::options ramo_test_source_path)
endfunction()

foreach(_f collision controller controller_adversarial foundation hal manifold qp trajectory)  # the fragments (*.cmake), listed
  include(${CMAKE_CURRENT_SOURCE_DIR}/${_f}.cmake)
endforeach()
