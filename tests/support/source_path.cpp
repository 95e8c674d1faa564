#include "source_path.hpp"

#include <filesystem>

namespace ramo::test {

// Through std::filesystem::path, whose operator/ is out of line in libstdc++: no inlined
// concatenation of a literal of known length for GCC's -Warray-bounds to misjudge.
std::string sourcePath(std::string_view rel) {
  return (std::filesystem::path(RAMO_SOURCE_DIR) / rel).string();
}

}  // namespace ramo::test
