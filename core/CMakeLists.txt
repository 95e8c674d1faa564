# ramo::core — all real-time computation (Eigen, libccd only; no OS, HAL or config headers).
# Every .cpp under src/ belongs to the core (one folder per area: qp/, trajectory/, ...).
file(GLOB_RECURSE RAMO_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(ramo_core ${RAMO_CORE_SOURCES})
add_library(ramo::core ALIAS ramo_core)
target_include_directories(ramo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ramo_core PUBLIC Eigen3::Eigen ccd PRIVATE ramo::options ramo::rt_options)
target_compile_definitions(ramo_core PUBLIC EIGEN_MPL2_ONLY)

add_subdirectory(learn)
