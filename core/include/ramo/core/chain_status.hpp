#pragma once
/// Result of buildChain(), in a header of its own (no includes).

namespace ramo {

/// Result of buildChain(); negative values are errors.
enum class ChainStatus : int {
  kOk = 0,
  kJointCountMismatch = -1,  ///< description has a different number of movable joints than NJ
  kBadAxis = -2,             ///< joint axis is zero or not finite
  kBadLimits = -3,           ///< lower > upper, or velocity limit <= 0, or not finite
};

[[nodiscard]] const char* toString(ChainStatus s);

}  // namespace ramo
