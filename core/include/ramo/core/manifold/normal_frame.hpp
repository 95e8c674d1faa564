#pragma once
/// The normal frame ^obj R_perp(u, v) = [x_perp y_perp z_perp] of eq. (7)-(8) and its
/// angular-velocity Jacobian w.r.t. (u, v), in the object frame.
///
///   z_perp = -(g_u x g_v) / |g_u x g_v|                                   eq. (7)
///   a      = x_0 - (x_0 . z_perp) z_perp                                  eq. (8)
///   x_perp = a / |a|     (eq. 8 does not normalise; we must)
///   y_perp = z_perp x x_perp
///
/// x_0, z_0 are the columns of ^obj R_0, the initial task-frame orientation in {obj}.
///
/// Degenerate case (paper sec. VII): a -> 0 when z_perp is parallel to x_0. No
/// continuous choice of x_perp exists for every normal (hairy-ball theorem), so the
/// question is only where the unavoidable singularity goes. Near the degeneracy,
/// for s = |a| below kBlendHigh, x_perp is blended (C1 smoothstep in s, weight 1 at
/// s >= kBlendHigh, 0 at s <= kBlendLow) towards the minimal-rotation axis
///   b = Rmin(z_0 -> z_perp) x_0
/// (x_0 carried by the smallest rotation that turns the initial tool axis z_0 onto the
/// normal). b is perpendicular to z_perp, unit, and smooth except at z_perp = -z_0.
/// Result, proven in docs/manifold.md and tested:
///   - s >= kBlendHigh (the normal at least 30 deg away from x_0): exactly eq. (8);
///   - for every normal with z_perp . z_0 >= 0 (the surface faces the tool's initial
///     approach direction, which is where grasps are taken), including z_perp = +-x_0,
///     the frame is well-defined, orthonormal and C1;
///   - the only normals where the blend can vanish lie in the blend band AND face away
///     from the tool (z_perp . z_0 < 0); there `normalFrame` reports kDegenerateFrame
///     and uses x_perp = the {obj} axis least parallel to z_perp, projected (finite,
///     locally smooth, not continuous with the regular frame).

#include <cstdint>

#include "ramo/core/manifold/manifold_status.hpp"
#include "ramo/core/manifold/surface.hpp"

namespace ramo::manifold {

/// s = |x_0 - (x_0 . z) z| below which the blend starts / is complete (dimensionless, = sin of
/// the angle between x_0 and the normal).
inline constexpr double kBlendHigh = 0.5;
inline constexpr double kBlendLow = 0.0;
/// |g_u x g_v| (m^2) below which a surface point counts as singular.
inline constexpr double kSingularCrossNorm = 1e-12;

/// The normal frame at one surface point.
struct NormalFrame {
  Mat3 R = Mat3::Identity();         ///< ^obj R_perp = [x y z]
  Vec3 omega_u = Vec3::Zero();       ///< angular velocity of R per unit u, {obj} (rad/unit u)
  Vec3 omega_v = Vec3::Zero();       ///< angular velocity of R per unit v, {obj}
  Vec3 dz_du = Vec3::Zero();         ///< d z_perp / du
  Vec3 dz_dv = Vec3::Zero();         ///< d z_perp / dv
  double eq8_weight = 1.0;           ///< 1 = pure eq. (8), 0 = pure minimal-rotation fallback
};

/// Computes the frame of eq. (7)-(8) with the degenerate-case blend, from the surface
/// point (with second derivatives) and ^obj R_0. Allocation-free.
[[nodiscard]] ManifoldStatus normalFrame(const SurfacePoint& p, const Mat3& R0_obj, NormalFrame& out);

}  // namespace ramo::manifold
