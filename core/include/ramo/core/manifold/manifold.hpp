#pragma once
/// The allowable manifold (paper sec. IV): goal pose Gamma_G(chi_am) = {p_G, R_G} of
/// eq. (9)-(10) with Jacobians, the bounds of constraint 1 and the preferred values of
/// constraint 2 as plain rows the controller turns into QP constraints.
///
/// chi_am = [u, v, chi_tool] (2 + T values; u, v in the surface's units, phi in m,
/// theta in rad). With Gamma_obj = {p_obj, R_obj} (world) and ^obj R_0 the initial
/// task-frame orientation in {obj}:
///
///   A      = R_obj ^obj R_perp(u, v)                         normal frame, world
///   R_G    = A  prod_{theta_k in chi_tool, in order} Rot(axis_k, theta_k)      eq. (10)
///   p_G    = p_obj + R_obj g(u, v) + R_T sum_i phi_i e_axis_i                  eq. (9)
///   R_T    = R_G (TranslationFrame::kGoal, default) or A (kNormal)
///
/// i.e. (kGoal) Gamma_G = Gamma_obj * Gamma_perp(u, v) * Rot(Theta) * Trans(Phi).
///
/// Jacobians (all world frame):
///   dp_dchi  (3 x (2+T))  d p_G / d chi_am
///   dw_dchi  (3 x (2+T))  omega_G = dw_dchi * chi_am_dot, with R_G' = [omega_G]x R_G
///   dp_dobject, dw_dobject (3 x 6) w.r.t. the object twist [v_obj; omega_obj]: v_obj =
///   p_obj' (velocity of the object-frame origin), R_obj' = [omega_obj]x R_obj.
///
/// Per-cycle functions are allocation-free and exception-free.

#include <array>
#include <cstdint>
#include <limits>

#include "ramo/core/dims.hpp"
#include "ramo/core/manifold/any_surface.hpp"
#include "ramo/core/manifold/normal_frame.hpp"
#include "ramo/core/manifold/tool_dofs.hpp"

namespace ramo::manifold {

/// Bounds (constraint 1) and preferred values (constraint 2) of chi_am = [u, v, chi_tool].
template <int T>
struct ManifoldBounds {
  static constexpr int kDofs = 2 + T;
  using Vec = Eigen::Matrix<double, kDofs, 1>;
  Vec lower = Vec::Constant(-std::numeric_limits<double>::infinity());  ///< per DOF
  Vec upper = Vec::Constant(std::numeric_limits<double>::infinity());   ///< per DOF
  Vec preferred = Vec::Zero();                                         ///< V_pref, eq. (15)
  std::array<bool, static_cast<std::size_t>(kDofs)> has_preferred{};  ///< which DOF have one
};

/// The const model of one allowable manifold: surface, tool DOF, bounds, reference.
template <int T, Surface S = AnySurface>
struct AllowableManifold {
  static constexpr int kToolDofs = T;
  static constexpr int kDofs = 2 + T;
  using Chi = Eigen::Matrix<double, kDofs, 1>;
  using SurfaceType = S;

  S surface{};
  ToolDofSet<T> tool{};
  TranslationFrame translate_along = TranslationFrame::kGoal;
  /// ^obj R_0 of eq. (8): the initial task-frame orientation, in {obj}. Set it once per
  /// task start with setInitialTaskFrame(); it then moves rigidly with the object.
  Mat3 reference_obj = Mat3::Identity();
  ManifoldBounds<T> bounds{};
};

/// The manifold of deployment D (the controller's type): T = D::kToolDofs, surface from the YAML.
template <class D>
using ManifoldFor = AllowableManifold<D::kToolDofs, AnySurface>;

/// Sets ^obj R_0 = R_obj^T R_tf(t = 0) (start-up / task start, not per cycle).
template <int T, Surface S>
void setInitialTaskFrame(AllowableManifold<T, S>& m, const Mat3& R_object_world, const Mat3& R_tf0_world) {
  m.reference_obj = so3::orthonormalize(R_object_world.transpose() * R_tf0_world);
}

/// Goal pose and its Jacobians; the surface point and normal frame are kept for
/// diagnostics (and for constraint code that needs the normal).
template <int T>
struct GoalPose {
  static constexpr int kDofs = 2 + T;
  using JacChi = Eigen::Matrix<double, 3, kDofs>;
  using JacObject = Eigen::Matrix<double, 3, 6>;
  Vec3 p = Vec3::Zero();                     ///< p_G, world, m
  Mat3 R = Mat3::Identity();                 ///< R_G, world
  JacChi dp_dchi = JacChi::Zero();           ///< m per unit of chi
  JacChi dw_dchi = JacChi::Zero();           ///< rad per unit of chi (world angular velocity)
  JacObject dp_dobject = JacObject::Zero();  ///< w.r.t. [v_obj; omega_obj]
  JacObject dw_dobject = JacObject::Zero();  ///< w.r.t. [v_obj; omega_obj]
  SurfacePoint surface_point;                ///< g(u, v) etc., {obj}
  NormalFrame normal;                        ///< ^obj R_perp etc., {obj}
};

/// eq. (9)-(10) and all Jacobians. Outputs are always finite for finite inputs; a
/// negative status says which fallback was used (normal_frame.hpp).
template <int T, Surface S>
[[nodiscard]] ManifoldStatus goalPose(const AllowableManifold<T, S>& m, const Pose& object,
                                      const typename AllowableManifold<T, S>::Chi& chi, GoalPose<T>& out);

/// Kind of a manifold constraint row.
enum class ManifoldRowKind : std::uint8_t {
  kBound,           ///< constraint 1 on one variable: lower <= chi_i <= upper (hard, two-sided)
  kNonlinearBound,  ///< constraint 1, eq. (14): lower (-inf) <= e(u, v) <= upper (0)
  kPreferred,       ///< constraint 2, eq. (15): e = chi_i - V_pref -> 0 (soft equality)
};

/// One row "lower <= e(chi_am) <= upper" with e's value and gradient over chi_am. The
/// controller makes it an eq. (12) row: gradient * chi_am_dot within
/// [k (lower - value), k (upper - value)] (for kPreferred: = -k value), and places the
/// gradient in the chi_am columns of its Jacobian. Weights and gains are the controller's.
template <int T>
struct ManifoldRow {
  ManifoldRowKind kind = ManifoldRowKind::kBound;
  int variable = -1;  ///< index into chi_am for kBound/kPreferred, -1 for kNonlinearBound
  double value = 0.0;
  Eigen::Matrix<double, 1, 2 + T> gradient = Eigen::Matrix<double, 1, 2 + T>::Zero();
  double lower = 0.0;
  double upper = 0.0;
};

/// All manifold rows at chi_am: one kBound per variable with a finite bound, the
/// surface's nonlinear bounds, one kPreferred per variable that has a preferred value.
template <int T>
struct ManifoldRows {
  static constexpr int kCapacity = 2 * (2 + T) + kMaxNonlinearBounds;
  int count = 0;
  std::array<ManifoldRow<T>, static_cast<std::size_t>(kCapacity)> rows{};
};

/// Fills `out` (allocation-free; the row set and order depend only on the model).
template <int T, Surface S>
void manifoldRows(const AllowableManifold<T, S>& m, const typename AllowableManifold<T, S>::Chi& chi,
                  ManifoldRows<T>& out);

/// True if chi_am is inside every bound and nonlinear bound (tolerance tol, units of chi).
template <int T, Surface S>
[[nodiscard]] bool insideBounds(const AllowableManifold<T, S>& m, const typename AllowableManifold<T, S>::Chi& chi,
                                double tol = 0.0);

/// Deterministic low-discrepancy sample number `index` (Halton, bases 2, 3, 5, ...) of the
/// bound box of chi_am (a DOF with infinite bounds gets its preferred value or 0).
/// Returns false when the sample violates a nonlinear bound (the caller skips it).
template <int T, Surface S>
[[nodiscard]] bool sampleChi(const AllowableManifold<T, S>& m, std::uint64_t index,
                             typename AllowableManifold<T, S>::Chi& out);

}  // namespace ramo::manifold

#include "ramo/core/manifold/manifold_impl.hpp"
