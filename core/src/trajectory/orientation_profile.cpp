#include "ramo/core/trajectory/orientation_profile.hpp"

namespace ramo::traj {

void OrientationProfile::setStart(const Mat3& R0) {
  R0_ = R0;
  setTarget(RG_);
}

void OrientationProfile::setTarget(const Mat3& R_G) {
  RG_ = R_G;
  phi_ = so3::log(RG_ * R0_.transpose());
  jl_inv_phi_ = so3::leftJacobianInverse(phi_);
}

void OrientationProfile::evaluate(double s, OrientationPoint& out) const {
  out.flags = 0;
  if (!(s >= 0.0)) {
    s = 0.0;
    out.flags |= kFlagClamped;
  } else if (s > 1.0) {
    s = 1.0;
    out.flags |= kFlagClamped;
  }
  out.s = s;
  const Vec3 w = s * phi_;
  out.R = so3::exp(w) * R0_;
  out.omega_s = phi_;  // J_l(s phi) phi = phi
  out.d_target = s * (so3::leftJacobian(w) * jl_inv_phi_);
}

}  // namespace ramo::traj
