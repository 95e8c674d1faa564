#pragma once
/// SO(3) / SE(3) helpers over Eigen fixed-size types.
///
/// Conventions: rotation vectors (axis-angle) are `Vec3` with angle = norm in rad;
/// angular velocities are expressed in the world (base) frame, so that R' = [w]x R.
/// Every function here is allocation-free and exception-free.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace ramo {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

/// Rigid transform: x_parent = R * x_child + p.
struct Pose {
  Mat3 R = Mat3::Identity();
  Vec3 p = Vec3::Zero();

  static Pose identity() { return {}; }
  [[nodiscard]] Pose operator*(const Pose& o) const { return {R * o.R, R * o.p + p}; }
  [[nodiscard]] Vec3 operator*(const Vec3& x) const { return R * x + p; }
  [[nodiscard]] Pose inverse() const {
    Pose out;
    out.R = R.transpose();
    out.p = -(out.R * p);
    return out;
  }
};

namespace so3 {

/// Skew-symmetric matrix [w]x such that [w]x v = w x v.
inline Mat3 hat(const Vec3& w) {
  Mat3 m;
  m << 0.0, -w.z(), w.y(),  //
      w.z(), 0.0, -w.x(),   //
      -w.y(), w.x(), 0.0;
  return m;
}

/// Inverse of hat() on the skew part of m.
inline Vec3 vee(const Mat3& m) { return {m(2, 1), m(0, 2), m(1, 0)}; }

/// Rotation about a unit axis by angle (rad), Rodrigues.
inline Mat3 axisAngle(const Vec3& unit_axis, double angle) {
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  const double t = 1.0 - c;
  const double x = unit_axis.x(), y = unit_axis.y(), z = unit_axis.z();
  Mat3 r;
  r << t * x * x + c, t * x * y - s * z, t * x * z + s * y,  //
      t * x * y + s * z, t * y * y + c, t * y * z - s * x,   //
      t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return r;
}

/// Elementary rotations (rad).
inline Mat3 rotX(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << 1, 0, 0, 0, c, -s, 0, s, c;
  return r;
}
inline Mat3 rotY(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << c, 0, s, 0, 1, 0, -s, 0, c;
  return r;
}
inline Mat3 rotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Mat3 r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}
/// Elementary rotation about axis 0 (x), 1 (y) or 2 (z).
inline Mat3 rotAxis(int axis, double a) { return axis == 0 ? rotX(a) : (axis == 1 ? rotY(a) : rotZ(a)); }

/// URDF roll-pitch-yaw: R = Rz(yaw) Ry(pitch) Rx(roll).
inline Mat3 rpy(double roll, double pitch, double yaw) { return rotZ(yaw) * rotY(pitch) * rotX(roll); }

/// Exponential map: rotation vector (rad) -> rotation matrix. Accurate for |w| -> 0.
inline Mat3 exp(const Vec3& w) {
  const double th2 = w.squaredNorm();
  const double th = std::sqrt(th2);
  double a, b;  // R = I + a [w] + b [w]^2
  if (th < 1e-4) {
    a = 1.0 - th2 / 6.0 + th2 * th2 / 120.0;
    b = 0.5 - th2 / 24.0 + th2 * th2 / 720.0;
  } else {
    a = std::sin(th) / th;
    b = (1.0 - std::cos(th)) / th2;
  }
  const Mat3 W = hat(w);
  return Mat3::Identity() + a * W + b * W * W;
}

/// Logarithm map: rotation matrix -> rotation vector with angle in [0, pi].
/// Accurate near 0 (series) and near pi (axis from the symmetric part).
inline Vec3 log(const Mat3& R) {
  const double tr = R.trace();
  const double cos_th = std::clamp((tr - 1.0) * 0.5, -1.0, 1.0);
  const Vec3 s = 0.5 * Vec3(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));  // sin(th) * axis
  const double sin_th = s.norm();
  const double th = std::atan2(sin_th, cos_th);
  if (th < 1e-4) {
    // th / sin(th) = 1 + th^2/6 + 7 th^4 / 360
    return (1.0 + th * th / 6.0 + 7.0 * th * th * th * th / 360.0) * s;
  }
  if (th < 3.14159265358979323846 - 1e-3) {
    return (th / sin_th) * s;
  }
  // Near pi: R = I + 2 sin^2(th/2)... use B = (R + R^T)/2 - cos(th) I = (1 - cos th) a a^T.
  const Mat3 B = 0.5 * (R + R.transpose()) - cos_th * Mat3::Identity();
  int k = 0;
  B.diagonal().maxCoeff(&k);
  Vec3 axis = B.col(k) / std::sqrt(std::max(B(k, k) * (1.0 - cos_th), 1e-300));
  axis.normalize();
  // Resolve the sign of the axis with the (small) skew part when it is informative.
  if (axis.dot(s) < 0.0) axis = -axis;
  return th * axis;
}

/// Left Jacobian of SO(3): d/dt exp(w) = [J_l(w) w']x exp(w) (spatial form).
inline Mat3 leftJacobian(const Vec3& w) {
  const double th2 = w.squaredNorm();
  const double th = std::sqrt(th2);
  double a, b;  // J = I + a [w] + b [w]^2
  if (th < 1e-4) {
    a = 0.5 - th2 / 24.0;
    b = 1.0 / 6.0 - th2 / 120.0;
  } else {
    a = (1.0 - std::cos(th)) / th2;
    b = (th - std::sin(th)) / (th2 * th);
  }
  const Mat3 W = hat(w);
  return Mat3::Identity() + a * W + b * W * W;
}

/// Inverse of the left Jacobian; singular at |w| = 2 pi (never reached for |w| <= pi).
inline Mat3 leftJacobianInverse(const Vec3& w) {
  const double th2 = w.squaredNorm();
  const double th = std::sqrt(th2);
  double b;  // J^-1 = I - 1/2 [w] + b [w]^2
  if (th < 1e-4) {
    b = 1.0 / 12.0 + th2 / 720.0;
  } else {
    b = (1.0 - th * std::sin(th) / (2.0 * (1.0 - std::cos(th)))) / th2;
  }
  const Mat3 W = hat(w);
  return Mat3::Identity() - 0.5 * W + b * W * W;
}

/// Rotation error of eq. (20): delta = log(R * R_f^T), the rotation vector that turns
/// R_f into R, in the world frame.
inline Vec3 rotationError(const Mat3& R, const Mat3& R_f) { return log(R * R_f.transpose()); }

/// Time derivative of the rotation error: with R' = [w]x R and R_f' = [w_f]x R_f,
/// delta' = J_l^-1(delta) (w - E w_f), E = R R_f^T. Returns the 3x3 maps
/// d(delta)/dw = J_l^-1(delta) and d(delta)/dw_f = -J_l^-1(delta) E.
struct RotationErrorDerivative {
  Mat3 d_omega;    ///< d delta / d w (world-frame angular velocity of R)
  Mat3 d_omega_f;  ///< d delta / d w_f (world-frame angular velocity of R_f)
};
inline RotationErrorDerivative rotationErrorDerivative(const Mat3& R, const Mat3& R_f, const Vec3& delta) {
  const Mat3 E = R * R_f.transpose();
  const Mat3 Jinv = leftJacobianInverse(delta);
  return {Jinv, -Jinv * E};
}

/// Geodesic interpolation from R0 (t = 0) to R1 (t = 1): exp(t log(R1 R0^T)) R0.
inline Mat3 interpolate(const Mat3& R0, const Mat3& R1, double t) { return exp(t * log(R1 * R0.transpose())) * R0; }

/// Projects a near-rotation matrix back onto SO(3) (polar decomposition via SVD-free
/// Gram-Schmidt of the columns; enough for re-orthonormalising accumulated round-off).
inline Mat3 orthonormalize(const Mat3& M) {
  Vec3 x = M.col(0).normalized();
  Vec3 y = (M.col(1) - x.dot(M.col(1)) * x).normalized();
  Mat3 r;
  r.col(0) = x;
  r.col(1) = y;
  r.col(2) = x.cross(y);
  return r;
}

}  // namespace so3
}  // namespace ramo
