// libFuzzer target: the task file (config/task_loader.hpp, docs/task-format.md), then the
// deployment checks of toTask<D> for both shipped deployments (the URDF and the model file
// it names are loaded there). The input sits beside links to config/'s folders
// (fuzz_config_file.hpp), so ../robots/ur10e.urdf and ../models/bin.yaml resolve.
// Any bytes load or throw ConfigError.
#include <cstddef>
#include <cstdint>

#include "fuzz_config_file.hpp"
#include "ramo/config/task_loader.hpp"
#include "ramo/core/dims.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = ramo::fuzz::sandbox().write(data, size);
  ramo::config::TaskDescription d;
  try {
    d = ramo::config::loadTaskDescription(path);
  } catch (const ramo::config::ConfigError&) {
    return 0;
  }
  try {
    (void)ramo::config::toTask<ramo::SuctionDims>(d);
  } catch (const ramo::config::ConfigError&) {
  }
  try {
    (void)ramo::config::toTask<ramo::GripperDims>(d);
  } catch (const ramo::config::ConfigError&) {
  }
  return 0;
}
