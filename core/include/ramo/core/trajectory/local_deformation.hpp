#pragma once
/// Local deformations of the learned path, eq. (2)-(5): H compact bumps of order 4
/// (eq. 3-4), with s-interval centres c_h and widths w_h from the task configuration,
/// applied along the normal N_f and bi-normal B_f of f_lm (eq. 5).
///
/// Degenerate frames (no NaN, ever): eq. (5) divides by |df_lm/ds| and |d_aux x T_f|.
/// Both norms are regularised, |v| -> sqrt(|v|^2 + eps^2), so the frame stays smooth and
/// its analytic derivatives stay exact and bounded:
///  - tangent: eps_T = kTangentEps * MotionModel::tangentScale() (1e-3 of the typical
///    |db/ds|). While |df_lm/ds| >> eps_T, T_f is unit to within eps_T^2/(2|t|^2); as the
///    tangent goes to zero, T_f, N_f and B_f fade continuously to zero, so the bumps
///    stop deforming the path there instead of pointing in a random direction.
///  - normal: eps_N = kNormalEps = 1e-3 (dimensionless, |d_aux x T_f| = sin of the angle).
///    Above ~0.6 deg between the tangent and d_aux N_f, B_f are unit to within 5e-3 (to
///    within 1e-6 above 40 deg); closer to parallel they shorten continuously to zero instead of flipping sign.
/// The flags kFlagTangentSmall / kFlagNearParallel report these regions (10 eps).

#include <Eigen/Core>
#include <array>
#include <cmath>

#include "ramo/core/so3.hpp"
#include "ramo/core/trajectory/motion_model.hpp"
#include "ramo/core/trajectory/trajectory_status.hpp"

namespace ramo::traj {

/// Per-bump parameters (units of s).
template <int H>
using BumpArray = std::array<double, static_cast<std::size_t>(H)>;

inline constexpr double kTangentEps = 1e-3;  ///< relative to MotionModel::tangentScale()
inline constexpr double kNormalEps = 1e-3;   ///< on |d_aux x T_f|


/// Order-4 bump of eq. (3)-(4): a = 16 s_h^2 (1 - s_h)^2 for s_h in [0, 1], else 0, with
/// s_h = (s - (c - w/2)) / w. C^1, peak 1 at s = c. Writes a and da/ds.
inline void bump(double s, double centre, double width, double& a, double& da_ds) {
  const double sh = (s - (centre - 0.5 * width)) / width;
  if (sh <= 0.0 || sh >= 1.0) {
    a = 0.0;
    da_ds = 0.0;
    return;
  }
  const double q = sh * (1.0 - sh);
  a = 16.0 * q * q;
  da_ds = 32.0 * q * (1.0 - 2.0 * sh) / width;
}

/// The H bump functions of eq. (2)-(4) (the s layout of the local deformations).
template <int H>
class LocalDeformation {
 public:
  static_assert(H >= 1, "at least one local deformation basis function");
  static constexpr int kBumps = H;
  using VecH = Eigen::Matrix<double, H, 1>;

  /// Sets centres c_h and widths w_h (units of s). Start-up; no allocation.
  [[nodiscard]] DeformationStatus configure(const BumpArray<H>& centres, const BumpArray<H>& widths) {
    for (int h = 0; h < H; ++h) {
      const auto hu = static_cast<std::size_t>(h);
      if (!std::isfinite(widths[hu]) || !(widths[hu] > 0.0)) return DeformationStatus::kBadWidth;
      if (!std::isfinite(centres[hu])) return DeformationStatus::kBadCentre;
    }
    centres_ = centres;
    widths_ = widths;
    return DeformationStatus::kOk;
  }

  /// H bumps spread evenly: centres (h + 1) / (H + 1), widths overlap * 2 / (H + 1)
  /// (overlap = 1: neighbouring bumps meet at each other's centres).
  static LocalDeformation evenlySpaced(double overlap = 1.0) {
    LocalDeformation d;
    for (int h = 0; h < H; ++h) {
      d.centres_[static_cast<std::size_t>(h)] = (h + 1.0) / (H + 1.0);
      d.widths_[static_cast<std::size_t>(h)] = overlap * 2.0 / (H + 1.0);
    }
    return d;
  }

  /// a_h(s) and da_h/ds for every h. Allocation-free.
  void evaluate(double s, VecH& a, VecH& da_ds) const {
    for (int h = 0; h < H; ++h) {
      const auto hu = static_cast<std::size_t>(h);
      bump(s, centres_[hu], widths_[hu], a(h), da_ds(h));
    }
  }

  [[nodiscard]] const BumpArray<H>& centres() const { return centres_; }
  [[nodiscard]] const BumpArray<H>& widths() const { return widths_; }

 private:
  BumpArray<H> centres_{};
  BumpArray<H> widths_{};
};

/// The frame of eq. (5) and its derivatives. Column 0 of each derivative is d/ds,
/// columns 1..M are d/dchi_lm (the tangent depends on both).
template <int M>
struct DeformationFrame {
  using Deriv = Eigen::Matrix<double, 3, 1 + M>;
  Vec3 T = Vec3::Zero();  ///< unit tangent T_f (regularised, see file comment)
  Vec3 N = Vec3::Zero();  ///< normal N_f = d_aux x T_f / |d_aux x T_f|
  Vec3 B = Vec3::Zero();  ///< bi-normal B_f = T_f x N_f
  Deriv dT = Deriv::Zero();
  Deriv dN = Deriv::Zero();
  Deriv dB = Deriv::Zero();
  std::uint8_t flags = 0;  ///< kFlagTangentSmall, kFlagNearParallel
};

/// Eq. (5) from tangent t = df_lm/ds and its derivatives dt = [d t/ds, d t/dchi_lm]
/// (3 x (1+M)), with d_aux unit and eps_t the absolute tangent regularisation (m).
template <int M>
void deformationFrame(const Vec3& d_aux, const Vec3& t, const Eigen::Matrix<double, 3, 1 + M>& dt, double eps_t,
                      DeformationFrame<M>& out) {
  out.flags = 0;
  const double t2 = t.squaredNorm();
  const double rho_t = std::sqrt(t2 + eps_t * eps_t);
  if (t2 < 100.0 * eps_t * eps_t) out.flags |= kFlagTangentSmall;
  out.T = t / rho_t;
  out.dT.noalias() = (dt - out.T * (out.T.transpose() * dt)) / rho_t;

  const Vec3 n = d_aux.cross(out.T);
  const double n2 = n.squaredNorm();
  const double rho_n = std::sqrt(n2 + kNormalEps * kNormalEps);
  if (n2 < 100.0 * kNormalEps * kNormalEps) out.flags |= kFlagNearParallel;
  out.N = n / rho_n;
  const Mat3 Dx = so3::hat(d_aux);
  const typename DeformationFrame<M>::Deriv dn = Dx * out.dT;
  out.dN.noalias() = (dn - out.N * (out.N.transpose() * dn)) / rho_n;

  out.B = out.T.cross(out.N);
  out.dB.noalias() = so3::hat(out.T) * out.dN - so3::hat(out.N) * out.dT;
}

}  // namespace ramo::traj
