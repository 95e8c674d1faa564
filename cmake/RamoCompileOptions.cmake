# Warning and code-generation options shared by every ramo target.
add_library(ramo_options INTERFACE)
add_library(ramo::options ALIAS ramo_options)
target_compile_options(ramo_options INTERFACE
  -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Wunused -Woverloaded-virtual -Wpedantic -Wdouble-promotion
  $<$<BOOL:${RAMO_WERROR}>:-Werror>
  # GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string (GCC bug 105651).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  $<$<BOOL:${RAMO_MARCH}>:-march=${RAMO_MARCH}>)
if(RAMO_ALLOC_CHECK)
  target_compile_definitions(ramo_options INTERFACE EIGEN_RUNTIME_NO_MALLOC RAMO_ALLOC_CHECK=1)
endif()

# The real-time core: no exceptions, no RTTI (STYLE.md).
add_library(ramo_rt_options INTERFACE)
add_library(ramo::rt_options ALIAS ramo_rt_options)
target_compile_options(ramo_rt_options INTERFACE -fno-exceptions -fno-rtti)

# The asan preset compiles at -O1 -g1, not -O2 (issue 20; -O1 is what the ASan documentation
# recommends for usable speed with readable reports). ASan+UBSan instrumentation makes the
# optimiser the cost of that build: measured CPU seconds (user+sys, no ccache) of the same
# TU at -O2 -> -O1: controller_gripper 102.2 -> 73.5, controller_suction 101.5 -> 63.0,
# simulator 103.2 -> 67.0, ppca 61.8 -> 52.1, qp_solver_64 34.6 -> 18.1,
# manifold 16.6 -> 11.6, normal_frame 15.7 -> 11.3, chain 15.0 -> 10.9, convex 12.7 -> 10.6,
# qp_builder 11.1 -> 8.0, cloud_index 8.7 -> 6.9: 488.6 -> 338.1 over these 12 (-31 %; the
# test PCH, front end only: 20.8 -> 19.7). The tests do not pay it back: the whole asan ctest
# at -O1 took 394.7 s of CPU (100 pass), the -O2 CI runs 395 s; the five slowest, CPU s at -O1
# (CI's -O2 time): test_sim 58.8 (62.3), test_firmware 59.6 (44.8), test_campaign 32.9 (32.3),
# test_controller_adversarial 26.6 (31.0), test_property_qp 27.9 (25.9). The release and
# aarch64 builds are untouched.
# Tried and dropped (session 13): the test sources alone at -O0 in this preset (their own PCH
# at -O0 too). Compile CPU s of five test TUs, -O1 -> -O0: trajectory_fd_test 31.2 -> 24.9,
# qp_test 31.7 -> 30.5, firmware_test 35.0 -> 27.6, controller_test 22.0 -> 15.2,
# manifold_goal_pose_test 24.0 -> 16.4 (143.9 -> 114.6, -20 %), but test code that
# instantiates Eigen and core's templates itself runs far slower under ASan at -O0:
# test_controller 27.3 -> 60.9 CPU s, more than the 6.8 s its compile saved.
