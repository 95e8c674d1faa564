#pragma once
/// Orientation profile, sec. III-B: linear interpolation in axis-angle from a known start
/// orientation R_0 (s = 0) to a variable target R_G (s = 1):
///   R_f(s) = exp(s phi) R_0,   phi = log(R_G R_0^T).
/// Derivatives (angular velocities in the world frame, R' = [w]x R as in so3.hpp):
///   dR_f/ds = [phi]x R_f                      (omega per unit s = phi, rad)
///   target moving with R_G' = [w_G]x R_G  =>  w_f = s J_l(s phi) J_l^-1(phi) w_G
/// so the total is w_f = phi * s' + d_target * w_G. The angle of R_G R_0^T is taken in
/// [0, pi] (so3::log); exactly at pi the rotation direction is ambiguous and log() picks one.
/// Allocation-free and exception-free.

#include <cstdint>

#include "ramo/core/so3.hpp"
#include "ramo/core/trajectory/eval_flags.hpp"

namespace ramo::traj {

/// R_f and its derivatives at one s.
struct OrientationPoint {
  Mat3 R = Mat3::Identity();         ///< R_f(s)
  Vec3 omega_s = Vec3::Zero();       ///< world angular velocity of R_f per unit s, rad: dR_f/ds = [omega_s]x R_f
  Mat3 d_target = Mat3::Zero();      ///< w_f = d_target * w_G (world angular velocity of the target), 1
  double s = 0.0;                    ///< the (clamped) s evaluated
  std::uint8_t flags = 0;            ///< kFlagClamped when s was outside [0, 1]
};

class OrientationProfile {
 public:
  /// Start orientation R_0 (the task frame at t = 0). Recomputes the cached target terms.
  void setStart(const Mat3& R0);
  /// Target orientation R_G (once per cycle; caches phi and J_l^-1(phi)).
  void setTarget(const Mat3& R_G);
  /// R_f(s) and its derivatives; s is clamped to [0, 1] (the derivatives are then those
  /// at the end, one-sided). Allocation-free.
  void evaluate(double s, OrientationPoint& out) const;

  [[nodiscard]] const Mat3& start() const { return R0_; }
  [[nodiscard]] const Mat3& target() const { return RG_; }
  /// phi = log(R_G R_0^T), rad.
  [[nodiscard]] const Vec3& rotation() const { return phi_; }

 private:
  Mat3 R0_ = Mat3::Identity();
  Mat3 RG_ = Mat3::Identity();
  Vec3 phi_ = Vec3::Zero();
  Mat3 jl_inv_phi_ = Mat3::Identity();
};

}  // namespace ramo::traj
