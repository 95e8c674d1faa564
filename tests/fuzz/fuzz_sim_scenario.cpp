// libFuzzer target: the scenario file (host-sim/sim scenario.hpp, docs/scenario-format.md).
// The input sits beside links to config/'s folders (fuzz_config_file.hpp), so the shipped
// references (../tasks/..., ../buses/..., ../clouds/...) resolve. Any bytes load or throw
// ConfigError.
#include <cstddef>
#include <cstdint>

#include "fuzz_config_file.hpp"
#include "ramo/sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = ramo::fuzz::sandbox().write(data, size);
  try {
    (void)ramo::sim::loadScenario(path);
  } catch (const ramo::config::ConfigError&) {
  }
  return 0;
}
