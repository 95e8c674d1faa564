#pragma once
/// Parts of the scenario reader that the campaign reader shares (host-sim/sim internal).

#include "ramo/config/yaml_reader.hpp"
#include "ramo/sim/scenario.hpp"

namespace ramo::sim {

/// `expected: {outcome, min_clearance, max_time, faults}` (docs/scenario-format.md); replaces
/// every field of `out`. max_time may not exceed duration_s.
void parseExpected(const config::YamlReader& r, const YAML::Node& n, double duration_s, Expected& out);

}  // namespace ramo::sim
