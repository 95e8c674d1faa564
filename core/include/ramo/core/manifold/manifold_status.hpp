#pragma once
/// Status of a manifold evaluation, in a header of its own.

#include <cstdint>

namespace ramo::manifold {

/// Status of a manifold evaluation; negative values are faults (outputs stay finite).
enum class ManifoldStatus : std::int8_t {
  kOk = 0,
  kSingularSurface = -1,  ///< |g_u x g_v| ~ 0 (e.g. a sphere pole): z_perp falls back to z_0, derivatives 0
  kDegenerateFrame = -2,  ///< x_perp undefined (the blend of normal_frame.hpp vanished); a fallback perpendicular is used
  kNonFinite = -3,        ///< a non-finite input
};

[[nodiscard]] const char* toString(ManifoldStatus s);

}  // namespace ramo::manifold
