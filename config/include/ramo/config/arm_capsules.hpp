#pragma once
/// The arm's surface as capsules (segment + radius) per link part, in the link's chain body
/// frame: `config/robots/<robot>.capsules.yaml` (`capsules: [{link, from, to, radius}]`, ends
/// in the URDF link frame, m; each file documents its fit). Two readers: the simulator's
/// ground truth (what the plant's arm occupies and its camera sees, host-sim arm_model.hpp),
/// and the perception side's self-filter (`perception.self_filter.robot_model`, the robot's
/// own points are those near its surface, docs/task-format.md).

#include <string>
#include <vector>

#include "ramo/core/chain.hpp"

namespace ramo::config {

struct ArmCapsule {
  std::string link;  ///< URDF link name
  int body = 0;      ///< chain body the link is fixed to
  Vec3 a, b;         ///< segment ends in the body frame, m
  double radius = 0.0;
};

/// Reads `file` for the links of `chain`. Throws ConfigError (file:line) for a missing or
/// malformed file, a link not on the chain or an implausible size.
[[nodiscard]] std::vector<ArmCapsule> loadArmCapsules(const std::string& file, const ChainDescription& chain);

}  // namespace ramo::config
