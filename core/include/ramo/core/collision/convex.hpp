#pragma once
/// Convex obstacles for the sphere distances of constraint 7 (eq. 21-22), on libccd.
///
/// Every obstacle is a *core* convex set K given by its support function plus a margin
/// (the radius of a sphere or a capsule): sphere = point + radius, capsule = segment +
/// radius, box, cylinder and convex point set have margin 0. Obstacles carry a pose that
/// the caller updates every cycle (moving obstacles).
///
/// Queries for a sphere (centre c, radius r) against an obstacle:
///  - intersects(): libccd MPR intersection test (ccdMPRIntersect) of the sphere grown by
///    the margin against the core.
///  - distance(): d = dist(c, K) - r - margin and dd/dc, within an influence distance. The
///    separation distance is computed by a GJK point-to-convex iteration on the same
///    support functions (libccd 2.1 has no separation-distance call; its EPA
///    ccdGJKPenetration allocates its polytope on the heap and MPR's depth is measured along
///    the centre-to-centre ray, not the minimum, see docs/collision.md). When c lies inside
///    the core the penetration depth and direction come from libccd ccdMPRPenetration.
///  - distanceMpr(): the pure libccd variant: penetration of the sphere inflated by the
///    influence distance, d = d_infl - depth (MPR); exact for sphere-sphere, on flat faces
///    and capsule sides, approximate near edges and corners. Kept as a cross-check.
/// Nothing here allocates or throws.

#include <cstddef>
#include <cstdint>

#include "ramo/core/collision/hull.hpp"
#include "ramo/core/collision/proximity.hpp"
#include "ramo/core/fixed_vector.hpp"

namespace ramo::collision {

enum class ConvexShape : std::uint8_t { kSphere, kBox, kCapsule, kCylinder, kPointSet };

[[nodiscard]] const char* toString(ConvexShape s);

/// A convex obstacle in its own frame (axis along local z for capsules and cylinders,
/// centred at the frame origin), placed in the world by `pose`.
struct ConvexObstacle {
  static constexpr std::size_t kMaxPoints = 64;  ///< vertices of a convex point set
  ConvexShape shape = ConvexShape::kSphere;
  Pose pose;                              ///< obstacle frame in the world; update per cycle
  double radius = 0.0;                    ///< sphere, capsule, cylinder radius (m)
  double half_length = 0.0;               ///< capsule segment / cylinder half length along z (m)
  Vec3 half_extents = Vec3::Zero();       ///< box half sizes (m)
  FixedVector<Vec3, kMaxPoints> points;   ///< point-set vertices in the obstacle frame (m)
  Vec3 centre_local = Vec3::Zero();       ///< an interior point of the core (frame), MPR's centre
};

[[nodiscard]] ConvexObstacle makeSphereObstacle(double radius, const Pose& pose);
[[nodiscard]] ConvexObstacle makeBoxObstacle(const Vec3& half_extents, const Pose& pose);
[[nodiscard]] ConvexObstacle makeCapsuleObstacle(double radius, double half_length, const Pose& pose);
[[nodiscard]] ConvexObstacle makeCylinderObstacle(double radius, double half_length, const Pose& pose);
/// Convex hull of points[0..n) (obstacle frame); false when n < 1 or n > kMaxPoints.
[[nodiscard]] bool makePointSetObstacle(const Vec3* points, int n, const Pose& pose, ConvexObstacle& out);

/// Margin added around the core (m): radius for spheres and capsules, else 0.
[[nodiscard]] double margin(const ConvexObstacle& o);
/// Support point of the core K in world direction `dir` (need not be unit): argmax_{x in K} dir.x.
[[nodiscard]] Vec3 coreSupport(const ConvexObstacle& o, const Vec3& dir);

/// libccd MPR intersection test of the sphere against the obstacle (touching counts).
[[nodiscard]] bool intersects(const WorldSphere& s, const ConvexObstacle& o);

/// Distance of the sphere to the obstacle if d < influence (m): see the file comment and
/// Proximity. `point` is the closest point on the obstacle surface. Returns out.found.
[[nodiscard]] bool distance(const WorldSphere& s, const ConvexObstacle& o, double influence, Proximity& out);

/// The libccd-only variant (MPR penetration of the sphere inflated by `influence`).
[[nodiscard]] bool distanceMpr(const WorldSphere& s, const ConvexObstacle& o, double influence, Proximity& out);

/// Point-to-core distance by GJK: closest point of K to c (world). Returns false when c is
/// inside K (then `closest` is unspecified). `iterations` receives the GJK iteration count.
[[nodiscard]] bool closestCorePoint(const ConvexObstacle& o, const Vec3& c, Vec3& closest, int& iterations);

}  // namespace ramo::collision
