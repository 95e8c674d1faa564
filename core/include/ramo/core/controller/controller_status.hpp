#pragma once
/// Result of Controller<D>::configure() / start(), in a header of its own (no includes) so
/// any file can name a status without parsing controller.hpp.

namespace ramo {

/// Result of configure()/start().
enum class [[nodiscard]] ControllerStatus : int {
  kOk = 0,
  kBadConfig = -1,        ///< non-positive dt, gains or weights, bad hull, bad instance s
  kBadSkinCell = -2,      ///< a skin cell on a body outside the chain
  kNotConfigured = -3,
  kNonFiniteStart = -4,   ///< start() got non-finite q or object pose
  kBadGoal = -5,          ///< start(): the goal pose on the manifold is not finite (e.g. an absurd surface size)
  kSelfCollision = -6,    ///< start(): two arm spheres that must keep apart overlap at the start posture
};
[[nodiscard]] const char* toString(ControllerStatus s);

}  // namespace ramo
