// libFuzzer target: the campaign file (host-sim/sim campaign.hpp, docs/campaign-format.md),
// its own parser around the base scenario's, then the draw of its first runs (what
// `ramo campaign` does next with the values read). The input sits beside links to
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
    const ramo::sim::NominalPath nominal = ramo::sim::nominalPath(c);
    std::vector<ramo::sim::DrawnValue> drawn;
    for (int i = 0; i < 3 && i < c.runs; ++i) {
      drawn.clear();
      (void)ramo::sim::drawRun(c, i, nominal, drawn);
    }
  } catch (const ramo::config::ConfigError&) {
  }
  return 0;
}
