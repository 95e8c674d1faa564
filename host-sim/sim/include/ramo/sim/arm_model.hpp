#pragma once
/// Ground-truth geometry of the arm's links for the simulator's clearance (issue 18): a
/// capsule (segment + radius) per link part, in the link's frame, read from
/// `<urdf stem>.capsules.yaml` beside the robot's URDF (docs/scenario-format.md, "Ground
/// truth"; the reader is config's, arm_capsules.hpp). The controller never avoids this
/// model: it is what the plant's arm occupies (the self-filter may use it to tell the robot's
/// own points, perception.self_filter.robot_model).

#include <string>
#include <vector>

#include "ramo/config/arm_capsules.hpp"
#include "ramo/core/chain.hpp"
#include "ramo/sim/scene.hpp"

namespace ramo::sim {

using config::ArmCapsule;

struct ArmModel {
  std::string file;               ///< where it was read from ("" = none beside the URDF)
  std::vector<ArmCapsule> capsules;
};

/// Reads the model beside `urdf` for the links of `chain` (an empty model when the file
/// does not exist). Throws config::ConfigError (file:line) for a malformed file, a link not
/// on the chain or an implausible size.
[[nodiscard]] ArmModel loadArmModel(const std::string& urdf, const ChainDescription& chain);

/// Signed distance between a capsule (segment a-b, radius r) and a convex solid: the
/// minimum of the solid's signed distance along the segment (a convex function of the
/// segment parameter, so a golden-section search finds it) minus r. Returns +inf without a
/// search when the solid is certainly farther than `skip_above` (the distance is
/// 1-Lipschitz: d(mid) - |b - a| / 2 bounds it from below).
[[nodiscard]] double capsuleDistance(const PlacedSolid& s, const Vec3& a, const Vec3& b, double r,
                                     double skip_above);

}  // namespace ramo::sim
