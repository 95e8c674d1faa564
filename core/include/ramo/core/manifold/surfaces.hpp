#pragma once
/// The shipped surfaces (paper sec. IV-A, use cases of sec. VI). All are expressed in the
/// object frame {obj}; all satisfy `Surface` with g_u x g_v pointing out of the object.
/// Dimensions in m, angles in rad.

#include <cstdint>

#include "ramo/core/manifold/surface.hpp"

namespace ramo::manifold {

/// Rectangle in the plane z = center.z of {obj}: g = center + (u, v, 0).
/// u in [-size_x/2, size_x/2], v in [-size_y/2, size_y/2]; outward normal +z_obj.
struct PlanePatch {
  static constexpr const char* kName = "plane";
  Vec3 center = Vec3::Zero();  ///< m
  double size_x = 0.1;         ///< full edge along x_obj, m (> 0)
  double size_y = 0.1;         ///< full edge along y_obj, m (> 0)

  [[nodiscard]] SurfacePoint evaluate(double u, double v) const;
  [[nodiscard]] SurfaceDomain domain() const;
};

/// Disk (e.g. the top of a cylinder): g = (u, v, height), outward normal +z_obj.
/// Cartesian parameters, so the disk has no singular point; the circle is the nonlinear
/// bound e = u^2 + v^2 - R^2 <= 0 of eq. (14), the box domain is [-R, R]^2.
struct Disk {
  static constexpr const char* kName = "disk";
  double radius = 0.05;  ///< R, m (> 0)
  double height = 0.0;   ///< z of the disk in {obj}, m

  [[nodiscard]] SurfacePoint evaluate(double u, double v) const;
  [[nodiscard]] SurfaceDomain domain() const;
  /// eq. (14): value u^2 + v^2 - R^2 (m^2), gradient (2u, 2v).
  void nonlinearBounds(double u, double v, NonlinearBounds& out) const;
};

/// Side of a cylinder about z_obj, base at z = 0: g = (R cos u, R sin u, v).
/// u = angle from x_obj (rad, periodic), v = height in [0, height] (m). Outward = radial.
struct CylinderSide {
  static constexpr const char* kName = "cylinder_side";
  double radius = 0.05;  ///< R, m (> 0)
  double height = 0.1;   ///< m (> 0)

  [[nodiscard]] SurfacePoint evaluate(double u, double v) const;
  [[nodiscard]] SurfaceDomain domain() const;
};

/// Sphere of radius R centred at the origin of {obj}, in "tilt" coordinates whose poles
/// are NOT at the top:
///   g = R (sin v, -cos v sin u, cos v cos u).
/// (u, v) = (0, 0) is the top +z_obj; u tilts the point about x_obj, v towards +x_obj.
/// The parameterisation is singular (g_u = 0) only at v = +-pi/2, the points +-R x_obj
/// on the equator, which sit away from the region a top-down pick uses. The natural
/// domain keeps |v| <= pi/2 - kPoleMargin; the loader refuses bounds reaching the
/// poles, and the normal frame reports kSingularSurface if one is ever evaluated.
/// u is periodic (a full turn about x_obj), so the whole sphere minus the two poles is
/// reachable: the upper hemisphere is u, v in [-pi/2, pi/2].
struct Sphere {
  static constexpr const char* kName = "sphere";
  static constexpr double kPoleMargin = 0.01;  ///< rad kept away from the poles
  double radius = 0.05;                        ///< R, m (> 0)

  [[nodiscard]] SurfacePoint evaluate(double u, double v) const;
  [[nodiscard]] SurfaceDomain domain() const;
};

/// The six faces of an axis-aligned box centred at the origin of {obj}.
enum class BoxFaceId : std::uint8_t { kPlusX, kMinusX, kPlusY, kMinusY, kPlusZ, kMinusZ };

/// One face of a box with full edge lengths `size`, centred at the origin of {obj}:
/// g = (size[n]/2) n + u t1 + v t2 with the outward face normal n and t1 x t2 = n:
///   +x: t1 = y, t2 = z   -x: t1 = z, t2 = y   +y: t1 = z, t2 = x
///   -y: t1 = x, t2 = z   +z: t1 = x, t2 = y   -z: t1 = y, t2 = x
/// u in [-size[t1]/2, size[t1]/2], v in [-size[t2]/2, size[t2]/2].
struct BoxFace {
  static constexpr const char* kName = "box_face";
  Vec3 size = Vec3::Constant(0.1);  ///< full edges along x, y, z of {obj}, m (> 0)
  BoxFaceId face = BoxFaceId::kPlusZ;

  [[nodiscard]] SurfacePoint evaluate(double u, double v) const;
  [[nodiscard]] SurfaceDomain domain() const;

  /// Axis indices (0 = x, 1 = y, 2 = z) of n, t1, t2 and the sign of n.
  struct Axes {
    int normal, t1, t2;
    double sign;
  };
  [[nodiscard]] Axes axes() const;
};

static_assert(Surface<PlanePatch> && Surface<Disk> && Surface<CylinderSide> && Surface<Sphere> && Surface<BoxFace>);
static_assert(SurfaceWithNonlinearBounds<Disk> && !SurfaceWithNonlinearBounds<PlanePatch>);

}  // namespace ramo::manifold
