#pragma once
/// Result of one sphere distance query (constraint 7, eq. 21-22).

#include "ramo/core/so3.hpp"

namespace ramo::collision {

/// Distance of a sphere (centre c, radius r) to an obstacle, valid when `found`.
///  - distance: d = ||c - p|| - r (m), signed: < 0 when the sphere penetrates;
///  - point: the closest obstacle point p (a cloud point, or the closest point on a convex
///    obstacle's surface), world frame (m);
///  - gradient: dd/dc, a unit vector (world frame) pointing from the obstacle to the
///    sphere centre. Where d is not differentiable (c == p) a documented unit vector is
///    returned (see the query) and `degenerate` is set.
/// `found` is false when nothing lies within the influence distance (d > d_infl); the
/// other fields are then unspecified.
struct Proximity {
  bool found = false;
  bool degenerate = false;
  double distance = 0.0;
  Vec3 point = Vec3::Zero();
  Vec3 gradient = Vec3::UnitZ();
};

}  // namespace ramo::collision
