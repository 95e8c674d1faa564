#pragma once
/// Surfaces g(u, v) of the allowable manifold (paper sec. IV-A), in the object frame {obj}.
///
/// A surface is any type satisfying the `Surface` concept below: it evaluates the point
/// g(u, v) with its first and second partial derivatives (the second ones are what the
/// Jacobian of the normal, eq. 7, needs) and states its natural parameter domain.
/// Optionally it provides nonlinear bounds e(u, v) <= 0 (eq. 14) through a member
/// `void nonlinearBounds(double u, double v, NonlinearBounds& out) const`.
///
/// Orientation convention of every shipped surface: g_u x g_v points OUT of the object,
/// so z_perp = -(g_u x g_v)/|g_u x g_v| (eq. 7) points INTO the object: it is the
/// approach direction of the tool's z axis at the goal.
///
/// Everything here is allocation-free, exception-free and usable per cycle.

#include <concepts>
#include <cstddef>

#include "ramo/core/fixed_vector.hpp"
#include "ramo/core/so3.hpp"

namespace ramo::manifold {

/// g(u, v) and its partial derivatives, object frame, m (and m/rad, m/rad^2 for angles).
struct SurfacePoint {
  Vec3 g = Vec3::Zero();    ///< point on the surface
  Vec3 gu = Vec3::Zero();   ///< dg/du
  Vec3 gv = Vec3::Zero();   ///< dg/dv
  Vec3 guu = Vec3::Zero();  ///< d2g/du2
  Vec3 guv = Vec3::Zero();  ///< d2g/dudv
  Vec3 gvv = Vec3::Zero();  ///< d2g/dv2
};

/// Natural range of one surface parameter (m or rad). A periodic parameter (an angle)
/// may be bounded by any interval of width <= 2 pi; a non-periodic one must stay inside
/// [lower, upper] or the goal leaves the modelled surface.
struct ParameterRange {
  double lower = 0.0;
  double upper = 0.0;
  bool periodic = false;
};

/// Natural (u, v) domain of a surface; the default bounds of constraint 1.
struct SurfaceDomain {
  ParameterRange u;
  ParameterRange v;
};

/// One nonlinear bound of constraint 1, e(u, v) <= 0 (eq. 14), with its gradient.
struct NonlinearBound {
  double value = 0.0;  ///< e(u, v); allowed when <= 0 (unit: the surface's, e.g. m^2)
  double d_u = 0.0;    ///< de/du
  double d_v = 0.0;    ///< de/dv
};

/// Capacity of nonlinear bounds one surface may declare.
inline constexpr int kMaxNonlinearBounds = 2;

/// The nonlinear bounds of one surface at (u, v).
using NonlinearBounds = FixedVector<NonlinearBound, static_cast<std::size_t>(kMaxNonlinearBounds)>;

/// What every surface must provide. `evaluate` must be defined for every (u, v) in its
/// domain (a singular point, |g_u x g_v| = 0, is reported by the normal frame, never UB).
template <class S>
concept Surface = requires(const S& s, double u, double v) {
  { s.evaluate(u, v) } -> std::same_as<SurfacePoint>;
  { s.domain() } -> std::same_as<SurfaceDomain>;
};

/// A surface that also declares nonlinear bounds.
template <class S>
concept SurfaceWithNonlinearBounds = Surface<S> && requires(const S& s, double u, double v, NonlinearBounds& nb) {
  { s.nonlinearBounds(u, v, nb) } -> std::same_as<void>;
};

/// The nonlinear bounds of `s` at (u, v); none for a surface that declares none.
template <Surface S>
inline void surfaceNonlinearBounds(const S& s, double u, double v, NonlinearBounds& out) {
  out.clear();
  if constexpr (SurfaceWithNonlinearBounds<S>) s.nonlinearBounds(u, v, out);
}

}  // namespace ramo::manifold
