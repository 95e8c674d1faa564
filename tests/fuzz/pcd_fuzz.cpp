// libFuzzer target: parsePcd on arbitrary bytes either returns a cloud or throws ConfigError.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "ramo/config/pcd_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto c = ramo::config::parsePcd(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.pcd");
    if (c.points.size() + static_cast<std::size_t>(c.skipped) > static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height))
      __builtin_trap();
  } catch (const ramo::config::ConfigError&) {
  }
  return 0;
}
