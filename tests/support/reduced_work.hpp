// Reduced work under the sanitizers and qemu (tests/CMakeLists.txt, ramo_test_reduced_work):
// a test that repeats one code path many times runs a prefix of its seeded sequence there,
// and the full count in the release build. Include only in targets given the definition.
#pragma once

#ifndef RAMO_TEST_REDUCED_WORK
#error "RAMO_TEST_REDUCED_WORK is not defined: call ramo_test_reduced_work(<target>) in CMake"
#endif

namespace ramo::test {

/// True in the asan and aarch64 (qemu) builds, false in the release build.
inline constexpr bool kReducedWork = RAMO_TEST_REDUCED_WORK != 0;

/// `full` in the release build, `reduced` where kReducedWork.
[[nodiscard]] constexpr int fullOrReduced(int full, int reduced) { return kReducedWork ? reduced : full; }

}  // namespace ramo::test
