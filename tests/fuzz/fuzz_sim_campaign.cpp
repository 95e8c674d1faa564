// libFuzzer target: the campaign file (host-sim/sim campaign.hpp, docs/campaign-format.md),
// its own parser around the base scenario's, then the draw of its first runs from the values
// read. nominalPath() is not called: it simulates the base scenario (seconds per input), so
// the draws take a fixed two-point nominal path instead. The input sits beside links to
// config/'s folders (fuzz_config_file.hpp), so `base: ../scenarios/...` resolves.
// Any bytes load or throw ConfigError.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_config_file.hpp"
#include "ramo/sim/campaign.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string& path = ramo::fuzz::sandbox().write(data, size);
  try {
    const ramo::sim::Campaign c = ramo::sim::loadCampaign(path);
    ramo::sim::NominalPath nominal;
    nominal.t = {0.0, 5.0};
    nominal.p = {ramo::Vec3(0.32, -0.23, 0.44), ramo::Vec3(0.55, 0.10, 0.08)};
    nominal.arc = {0.0, (nominal.p[1] - nominal.p[0]).norm()};
    nominal.time_to_goal_s = 5.0;
    std::vector<ramo::sim::DrawnValue> drawn;
    for (int i = 0; i < 3 && i < c.runs; ++i) {
      drawn.clear();
      (void)ramo::sim::drawRun(c, i, nominal, drawn);
    }
  } catch (const ramo::config::ConfigError&) {
  }
  return 0;
}
