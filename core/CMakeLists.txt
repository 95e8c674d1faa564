# ramo::core — all real-time computation (Eigen, libccd only; no OS, HAL or config headers).
# Every .cpp under src/ belongs to the core (one folder per area: qp/, trajectory/, ...).
file(GLOB_RECURSE RAMO_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# Controller<Suction7Dims> (the 7-joint deployment) is the costliest file of the build (~75 s
# of CPU) and no test, CLI or firmware steps it. The release preset builds it (so it stays
# compiled with -Werror in CI); the alloc, asan and aarch64 test presets leave it out. A
# target that then uses it fails to link (undefined Controller<Suction7Dims>::...): turn
# this on in that preset.
option(RAMO_CONTROLLER_SUCTION7 "Compile the explicit instantiation Controller<Suction7Dims> into ramo::core" ON)
if(NOT RAMO_CONTROLLER_SUCTION7)
  list(FILTER RAMO_CORE_SOURCES EXCLUDE REGEX "/controller/controller_suction7\\.cpp$")
endif()
add_library(ramo_core ${RAMO_CORE_SOURCES})
add_library(ramo::core ALIAS ramo_core)
target_include_directories(ramo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ramo_core PUBLIC Eigen3::Eigen ccd PRIVATE ramo::options ramo::rt_options)
target_compile_definitions(ramo_core PUBLIC EIGEN_MPL2_ONLY)

add_subdirectory(learn)
