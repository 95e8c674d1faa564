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
  src/controller/controller_gripper7.cpp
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
# Controller<Suction7Dims> and Controller<Gripper7Dims> (the 7-joint deployments, the Panda:
# docs/panda.md) are the costliest files of the build (~75 s of CPU each). The release preset
# builds them and runs their tests (the Panda controller test, scenarios and mini-campaigns);
# the alloc, asan and aarch64 test presets leave them out. ramo::core tells its users through
# RAMO_HAS_SUCTION7 / RAMO_HAS_GRIPPER7 (1 or 0): the deployment dispatch
# (config/deployment.hpp) offers "suction7" / "gripper7" only where it is 1, the firmware and
# the session replay instantiate them only then, and so do the tests that step them.
option(RAMO_CONTROLLER_SUCTION7 "Compile the explicit instantiation Controller<Suction7Dims> into ramo::core" ON)
if(NOT RAMO_CONTROLLER_SUCTION7)
  list(FILTER RAMO_CORE_SOURCES EXCLUDE REGEX "/controller/controller_suction7\\.cpp$")
endif()
option(RAMO_CONTROLLER_GRIPPER7 "Compile the explicit instantiation Controller<Gripper7Dims> into ramo::core" ON)
if(NOT RAMO_CONTROLLER_GRIPPER7)
  list(FILTER RAMO_CORE_SOURCES EXCLUDE REGEX "/controller/controller_gripper7\\.cpp$")
endif()
add_library(ramo_core ${RAMO_CORE_SOURCES})
add_library(ramo::core ALIAS ramo_core)
target_include_directories(ramo_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(ramo_core PUBLIC Eigen3::Eigen ccd PRIVATE ramo::options ramo::rt_options)
target_compile_definitions(ramo_core PUBLIC EIGEN_MPL2_ONLY RAMO_HAS_SUCTION7=$<BOOL:${RAMO_CONTROLLER_SUCTION7}>
                           RAMO_HAS_GRIPPER7=$<BOOL:${RAMO_CONTROLLER_GRIPPER7}>)

add_subdirectory(learn)
