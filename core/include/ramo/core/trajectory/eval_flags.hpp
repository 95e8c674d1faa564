#pragma once
/// Flags reported by the trajectory evaluations (never errors: every evaluation yields
/// finite, usable values).

#include <cstdint>

namespace ramo::traj {

/// Bits of the `flags` member of evaluation results.
enum EvalFlag : std::uint8_t {
  kFlagClamped = 1,       ///< s was outside [0, 1] and was clamped
  kFlagTangentSmall = 2,  ///< |df_lm/ds| below the regularisation scale (frame faded, see LocalDeformation)
  kFlagNearParallel = 4,  ///< tangent within ~0.6 deg of d_aux (N, B shortened, see LocalDeformation)
};

}  // namespace ramo::traj
