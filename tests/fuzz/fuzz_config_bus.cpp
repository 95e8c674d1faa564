// libFuzzer target: the bus file (config/bus_loader.hpp, docs/bus-format.md). Any bytes
// load (and pass or fail the load check with a ConfigError) or throw ConfigError.
#include <cstddef>
#include <cstdint>

#include "fuzz_config_file.hpp"
#include "ramo/config/bus_loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = ramo::fuzz::sandbox().write(data, size);
  try {
    const ramo::config::BusConfig c = ramo::config::loadBusConfig(path);
    if (c.buses.empty()) __builtin_trap();  // the loader refuses a file without buses
    (void)ramo::config::busLoads(c);
    ramo::config::checkBusLoads(c);
  } catch (const ramo::config::ConfigError&) {
  }
  return 0;
}
