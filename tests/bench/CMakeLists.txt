find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)
find_package(urdfdom REQUIRED)

# ramo_add_benchmark(name SOURCES ... LIBS ...)
function(ramo_add_benchmark name)
  cmake_parse_arguments(B "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${B_SOURCES})
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark ramo::options)
  target_compile_definitions(${name} PRIVATE RAMO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

if(RAMO_BUILD_TOOLS)
  ramo_add_benchmark(bench_kinematics SOURCES kinematics_bench.cpp
    LIBS ramo::config ${orocos_kdl_LIBRARIES} ${urdfdom_LIBRARIES})
  target_include_directories(bench_kinematics SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS} ${urdfdom_INCLUDE_DIRS})
endif()
