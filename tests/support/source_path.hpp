#pragma once
// test::sourcePath: the one place the tests learn where the checkout is.
#include <string>
#include <string_view>

namespace ramo::test {

/// The checkout's absolute path joined with `rel` (a path relative to the repository root,
/// e.g. "config/tasks/suction_sphere.yaml"): RAMO_SOURCE_DIR + "/" + rel. Defined in
/// source_path.cpp, the only test file that sees RAMO_SOURCE_DIR (ramo_test_source_path):
/// GCC 12 reports a bogus -Warray-bounds / -Wstringop-overflow in the memcpy of
/// `std::string(RAMO_SOURCE_DIR) + "/" + rel` when the path is a literal it can see, for some
/// lengths of the checkout path and some optimisation levels (a CI clone failed with it at
/// -O1 where a shorter path built), so no test builds the path itself.
std::string sourcePath(std::string_view rel);

}  // namespace ramo::test
