#pragma once
/// Builds a serial chain description from a URDF file (urdfdom), between a base link
/// and a tip link. Fixed joints are folded; revolute and prismatic joints about any
/// axis are kept with their limits. Continuous, floating and planar joints are refused.

#include <string>

#include "ramo/core/chain.hpp"
#include "ramo/config/error.hpp"

namespace ramo::config {

/// Throws ConfigError naming the file, the line and the element on any problem:
/// unreadable or malformed XML, urdfdom parse errors, a missing base or tip link,
/// a tip that is not below the base, a joint without <limit>, a joint type the chain
/// cannot represent.
ChainDescription loadUrdfChain(const std::string& urdf_path, const std::string& base_link,
                               const std::string& tip_link);

/// loadUrdfChain() then buildChain<NJ>(); a joint count different from NJ is reported
/// with both counts and the joint names found.
template <int NJ>
Chain<NJ> loadChain(const std::string& urdf_path, const std::string& base_link, const std::string& tip_link) {
  ChainDescription d = loadUrdfChain(urdf_path, base_link, tip_link);
  Chain<NJ> chain;
  const ChainStatus st = buildChain<NJ>(d, chain);
  if (st == ChainStatus::kJointCountMismatch) {
    std::string names;
    for (const auto& j : d.joints) names += (names.empty() ? "" : ", ") + j.name;
    throw ConfigError(urdf_path, 0,
                      "chain " + base_link + " -> " + tip_link + " has " + std::to_string(d.joints.size()) +
                          " movable joints (" + names + "), the compiled deployment expects " + std::to_string(NJ));
  }
  if (st != ChainStatus::kOk) throw ConfigError(urdf_path, 0, toString(st));
  return chain;
}

}  // namespace ramo::config
