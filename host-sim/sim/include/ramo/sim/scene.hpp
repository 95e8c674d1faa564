#pragma once
/// Scene geometry of host-sim: where the scripted solids are at a time, signed distances
/// (ground-truth clearance), the skin cells' distance model and the depth camera's
/// surface sampling. Host-side code (allocates freely; not in the firmware cycle).

#include <random>
#include <vector>

#include "ramo/sim/scenario.hpp"

namespace ramo::sim {

/// A solid placed in the world at one instant.
struct PlacedSolid {
  Shape shape;
  Pose pose;
  bool in_cloud = true;
  bool on_skin = true;
};

/// Position of a waypoint path at `t` (linear interpolation, ends held).
[[nodiscard]] Vec3 pathPosition(const std::vector<Waypoint>& path, double t);
/// Whether a moving solid exists at `t`.
[[nodiscard]] bool visibleAt(const MovingSolid& m, double t);
/// The object's true pose at `t` given its start pose and scripted moves.
[[nodiscard]] Pose objectPoseAt(const Pose& start, const std::vector<ObjectMove>& moves, double t);

/// Signed distance from a point to a solid's surface (m, < 0 inside).
[[nodiscard]] double signedDistance(const PlacedSolid& s, const Vec3& p);
/// The closest point of a solid's surface to `p` (for an outside `p`; inside: `p` itself).
[[nodiscard]] Vec3 closestPoint(const PlacedSolid& s, const Vec3& p);
/// Distance a proximity cell at `origin` looking along unit `n` measures to `s`: the ray
/// distance when the ray hits, else the distance to the closest point when that lies within
/// the half-angle `fov` of the cone; < 0 when the cell does not see the solid.
[[nodiscard]] double cellDistance(const PlacedSolid& s, const Vec3& origin, const Vec3& n, double fov);

/// Appends points on the camera-visible surface of `s` (every face except those facing
/// down) at `density` points per m², each with isotropic Gaussian noise `sigma`.
void sampleSurface(const PlacedSolid& s, double density, double sigma, std::mt19937_64& rng, std::vector<Vec3>& out);
/// Surface area sampleSurface() covers (m²).
[[nodiscard]] double sampledArea(const Shape& s);

}  // namespace ramo::sim
