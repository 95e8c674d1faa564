#pragma once
// Template definitions of manifold.hpp (included from there only).

#include <cmath>

namespace ramo::manifold {

template <int T, Surface S>
ManifoldStatus goalPose(const AllowableManifold<T, S>& m, const Pose& object,
                        const typename AllowableManifold<T, S>::Chi& chi, GoalPose<T>& out) {
  ManifoldStatus status = ManifoldStatus::kOk;
  if (!(chi.allFinite() && object.p.allFinite() && object.R.allFinite())) {
    out = GoalPose<T>{};
    return ManifoldStatus::kNonFinite;
  }
  out.surface_point = m.surface.evaluate(chi[0], chi[1]);
  status = normalFrame(out.surface_point, m.reference_obj, out.normal);
  if (status == ManifoldStatus::kNonFinite) {
    out = GoalPose<T>{};
    return status;
  }

  // eq. (10): A_0 = R_obj R_perp, A_k = A_{k-1} Rot(axis_k, theta_k); omega of theta_k is A_{k-1} e_axis.
  const Mat3 A0 = object.R * out.normal.R;
  const Vec3 w_u = object.R * out.normal.omega_u;
  const Vec3 w_v = object.R * out.normal.omega_v;
  Mat3 A = A0;
  Vec3 phi = Vec3::Zero();  // sum of phi_i e_axis_i, in the translation frame
  out.dw_dchi.setZero();
  out.dp_dchi.setZero();
  out.dw_dchi.col(0) = w_u;
  out.dw_dchi.col(1) = w_v;
  for (int i = 0; i < T; ++i) {
    const ToolDof& d = m.tool[i];
    if (d.kind == ToolDofKind::kRotation) {
      out.dw_dchi.col(2 + i) = A.col(d.axis);
      A = A * so3::rotAxis(d.axis, chi[2 + i]);
    } else {
      phi[d.axis] += chi[2 + i];
    }
  }
  out.R = A;
  const bool along_goal = m.translate_along == TranslationFrame::kGoal;
  const Mat3& RT = along_goal ? out.R : A0;
  const Vec3 offset = RT * phi;
  const Vec3 lever = object.R * out.surface_point.g + offset;  // p_G - p_obj
  out.p = object.p + lever;

  // eq. (9) differentiated: the offset turns with R_T.
  out.dp_dchi.col(0) = object.R * out.surface_point.gu + w_u.cross(offset);
  out.dp_dchi.col(1) = object.R * out.surface_point.gv + w_v.cross(offset);
  for (int i = 0; i < T; ++i) {
    const ToolDof& d = m.tool[i];
    if (d.kind == ToolDofKind::kRotation) {
      if (along_goal) out.dp_dchi.col(2 + i) = out.dw_dchi.col(2 + i).cross(offset);
    } else {
      out.dp_dchi.col(2 + i) = RT.col(d.axis);
    }
  }

  // Object twist [v; omega]: p_G' = v + omega x (p_G - p_obj), omega_G = omega.
  out.dp_dobject.template leftCols<3>().setIdentity();
  out.dp_dobject.template rightCols<3>() = -so3::hat(lever);
  out.dw_dobject.template leftCols<3>().setZero();
  out.dw_dobject.template rightCols<3>().setIdentity();
  return status;
}

template <int T, Surface S>
void manifoldRows(const AllowableManifold<T, S>& m, const typename AllowableManifold<T, S>::Chi& chi,
                  ManifoldRows<T>& out) {
  constexpr int kN = 2 + T;
  out.count = 0;
  auto push = [&out]() -> ManifoldRow<T>& {
    ManifoldRow<T>& r = out.rows[static_cast<std::size_t>(out.count++)];
    r.gradient.setZero();
    return r;
  };
  for (int i = 0; i < kN; ++i) {
    if (!std::isfinite(m.bounds.lower[i]) && !std::isfinite(m.bounds.upper[i])) continue;
    ManifoldRow<T>& r = push();
    r.kind = ManifoldRowKind::kBound;
    r.variable = i;
    r.value = chi[i];
    r.gradient[i] = 1.0;
    r.lower = m.bounds.lower[i];
    r.upper = m.bounds.upper[i];
  }
  NonlinearBounds nb;
  surfaceNonlinearBounds(m.surface, chi[0], chi[1], nb);
  for (const NonlinearBound& b : nb) {
    ManifoldRow<T>& r = push();
    r.kind = ManifoldRowKind::kNonlinearBound;
    r.variable = -1;
    r.value = b.value;
    r.gradient[0] = b.d_u;
    r.gradient[1] = b.d_v;
    r.lower = -std::numeric_limits<double>::infinity();
    r.upper = 0.0;
  }
  for (int i = 0; i < kN; ++i) {
    if (!m.bounds.has_preferred[static_cast<std::size_t>(i)]) continue;
    ManifoldRow<T>& r = push();
    r.kind = ManifoldRowKind::kPreferred;
    r.variable = i;
    r.value = chi[i] - m.bounds.preferred[i];
    r.gradient[i] = 1.0;
    r.lower = 0.0;
    r.upper = 0.0;
  }
}

template <int T, Surface S>
bool insideBounds(const AllowableManifold<T, S>& m, const typename AllowableManifold<T, S>::Chi& chi, double tol) {
  for (int i = 0; i < 2 + T; ++i) {
    if (!(chi[i] >= m.bounds.lower[i] - tol && chi[i] <= m.bounds.upper[i] + tol)) return false;
  }
  NonlinearBounds nb;
  surfaceNonlinearBounds(m.surface, chi[0], chi[1], nb);
  for (const NonlinearBound& b : nb) {
    if (b.value > tol) return false;
  }
  return true;
}

namespace detail {
inline double radicalInverse(std::uint64_t index, std::uint64_t base) {
  double inv = 1.0 / static_cast<double>(base), f = inv, r = 0.0;
  while (index > 0) {
    r += f * static_cast<double>(index % base);
    index /= base;
    f *= inv;
  }
  return r;
}
inline constexpr std::array<std::uint64_t, 16> kHaltonBases = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53};
}  // namespace detail

template <int T, Surface S>
bool sampleChi(const AllowableManifold<T, S>& m, std::uint64_t index, typename AllowableManifold<T, S>::Chi& out) {
  static_assert(2 + T <= 16, "Halton bases for at most 16 DOF");
  for (int i = 0; i < 2 + T; ++i) {
    const double lo = m.bounds.lower[i], hi = m.bounds.upper[i];
    if (std::isfinite(lo) && std::isfinite(hi)) {
      // index + 1 skips the all-zero first Halton point (a corner of the box).
      const double t = detail::radicalInverse(index + 1, detail::kHaltonBases[static_cast<std::size_t>(i)]);
      out[i] = lo + t * (hi - lo);
    } else {
      out[i] = m.bounds.has_preferred[static_cast<std::size_t>(i)] ? m.bounds.preferred[i] : 0.0;
    }
  }
  return insideBounds(m, out);
}

// The deployments' instantiations live in core/src/manifold/manifold.cpp.
#define RAMO_MANIFOLD_EXTERN(T_)                                                                                  \
  extern template ManifoldStatus goalPose<T_, AnySurface>(const AllowableManifold<T_, AnySurface>&, const Pose&, \
                                                          const AllowableManifold<T_, AnySurface>::Chi&,         \
                                                          GoalPose<T_>&);                                        \
  extern template void manifoldRows<T_, AnySurface>(const AllowableManifold<T_, AnySurface>&,                    \
                                                    const AllowableManifold<T_, AnySurface>::Chi&,               \
                                                    ManifoldRows<T_>&);
RAMO_MANIFOLD_EXTERN(1)
RAMO_MANIFOLD_EXTERN(3)
#undef RAMO_MANIFOLD_EXTERN

}  // namespace ramo::manifold
