# ramo::core — all real-time computation (Eigen, libccd only; no OS, HAL or config headers).
# Sources listed (issue 20, as CMake's documentation recommends over a glob): a new .cpp is
# added here. One folder per area: qp/, trajectory/, ...
set(RAMO_CORE_SOURCES
  src/chain.cpp
  src/chain_status.cpp
  src/collision/cloud_build_status.cpp
  src/collision/cloud_index.cpp
  src/collision/convex.cpp
  src/controller/controller_gripper.cpp
  src/controller/controller_status.cpp
  src/controller/controller_suction.cpp
  src/controller/controller_suction7.cpp
  src/controller/faults.cpp
  src/manifold/manifold.cpp
  src/manifold/manifold_status.cpp
  src/manifold/normal_frame.cpp
  src/manifold/surfaces.cpp
  src/qp/qp_builder.cpp
  src/qp/qp_solver_40.cpp
  src/qp/qp_solver_64.cpp
  src/qp/qp_solver_8.cpp
  src/qp/qp_status.cpp
  src/trajectory/instantiations.cpp
  src/trajectory/orientation_profile.cpp
  src/trajectory/trajectory_status.cpp)
list(TRANSFORM RAMO_CORE_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
# Controller<Suction7Dims> (the 7-joint deployment, the Panda: docs/panda.md) is the costliest
# file of the build (~75 s of CPU). The release preset builds it and runs its tests (the
# Panda controller test, scenario and mini-campaign); the alloc, asan and aarch64 test
# presets leave it out. ramo::core tells its users through RAMO_HAS_SUCTION7 (1 or 0): the
# deployment dispatch (config/deployment.hpp) offers "suction7" only where it is 1, and
# tests that step it are built only then.
option(RAMO_CONTROLLER_SUCTION7 "Compile the explicit instantiation Controller<Suction7Dims> into ramo::core" ON)
if(NOT RAMO_CONTROLLER_SUCTION7)
  list(FILTER RAMO_CORE_SOURCES EXCLUDE REGEX "/controller/controller_suction7\\.cpp$")
endif()
add_library(ramo_core ${RAMO_CORE_SOURCES})
add_library(ramo::core ALIAS ramo_core)
target_include_directories(ramo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ramo_core PUBLIC Eigen3::Eigen ccd PRIVATE ramo::options ramo::rt_options)
target_compile_definitions(ramo_core PUBLIC EIGEN_MPL2_ONLY RAMO_HAS_SUCTION7=$<BOOL:${RAMO_CONTROLLER_SUCTION7}>)

add_subdirectory(learn)
