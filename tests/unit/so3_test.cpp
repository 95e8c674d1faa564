#include <gtest/gtest.h>

#include <random>

#include "ramo/core/so3.hpp"

namespace ramo {
namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Vec3(n(rng), n(rng), n(rng)).normalized();
}

TEST(So3, ExpIsRodrigues) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 200; ++i) {
    const Vec3 a = randomUnit(rng);
    const double th = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
    EXPECT_TRUE(so3::exp(th * a).isApprox(so3::axisAngle(a, th), 1e-13));
    EXPECT_TRUE(so3::exp(th * a).isApprox(Eigen::AngleAxisd(th, a).toRotationMatrix(), 1e-13));
  }
}

TEST(So3, LogInvertsExpAcrossTheRange) {
  std::mt19937_64 rng(2);
  // Include angles very near 0 and very near pi, where naive formulas lose digits.
  const double angles[] = {0.0, 1e-12, 1e-8, 1e-5, 1e-3, 0.5, 1.0, 2.0, 3.0, kPi - 1e-2, kPi - 1e-4, kPi - 1e-7, kPi - 1e-10};
  for (double th : angles) {
    for (int k = 0; k < 50; ++k) {
      const Vec3 a = randomUnit(rng);
      const Vec3 w = th * a;
      const Vec3 back = so3::log(so3::exp(w));
      EXPECT_NEAR((back - w).norm(), 0.0, 1e-9 * std::max(1.0, 1.0 / std::max(kPi - th, 1e-6)) + 1e-12)
          << "theta " << th;
      EXPECT_TRUE(so3::exp(back).isApprox(so3::exp(w), 1e-12));
    }
  }
}

TEST(So3, LogAtExactlyPi) {
  for (int axis = 0; axis < 3; ++axis) {
    const Mat3 R = so3::rotAxis(axis, kPi);
    const Vec3 w = so3::log(R);
    EXPECT_NEAR(w.norm(), kPi, 1e-12);
    EXPECT_NEAR(std::abs(w[axis]), kPi, 1e-12);
    EXPECT_TRUE(so3::exp(w).isApprox(R, 1e-12));
  }
}

TEST(So3, ElementaryRotationsAndRpy) {
  EXPECT_TRUE(so3::rotX(0.3).isApprox(so3::axisAngle(Vec3::UnitX(), 0.3)));
  EXPECT_TRUE(so3::rotY(0.3).isApprox(so3::axisAngle(Vec3::UnitY(), 0.3)));
  EXPECT_TRUE(so3::rotZ(0.3).isApprox(so3::axisAngle(Vec3::UnitZ(), 0.3)));
  const Mat3 R = so3::rpy(0.1, 0.2, 0.3);
  const Mat3 E = (Eigen::AngleAxisd(0.3, Vec3::UnitZ()) * Eigen::AngleAxisd(0.2, Vec3::UnitY()) *
                  Eigen::AngleAxisd(0.1, Vec3::UnitX()))
                     .toRotationMatrix();
  EXPECT_TRUE(R.isApprox(E, 1e-14));
}

TEST(So3, LeftJacobianMatchesFiniteDifferences) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 100; ++i) {
    const Vec3 w = std::uniform_real_distribution<double>(0.0, 3.0)(rng) * randomUnit(rng);
    const Vec3 dw = randomUnit(rng);
    const double h = 1e-6;
    // exp(w + h dw) exp(w)^T = exp(h J_l dw) to first order.
    const Mat3 dR = so3::exp(w + h * dw) * so3::exp(w).transpose();
    const Vec3 fd = so3::log(dR) / h;
    EXPECT_NEAR((fd - so3::leftJacobian(w) * dw).norm(), 0.0, 1e-5);
    EXPECT_TRUE((so3::leftJacobian(w) * so3::leftJacobianInverse(w)).isIdentity(1e-10));
  }
}

TEST(So3, RotationErrorDerivativeMatchesFiniteDifferences) {
  std::mt19937_64 rng(4);
  for (int i = 0; i < 200; ++i) {
    const Mat3 R = so3::exp(2.0 * randomUnit(rng));
    const Mat3 Rf = so3::exp(2.0 * randomUnit(rng));
    const Vec3 w = randomUnit(rng), wf = randomUnit(rng);
    const Vec3 delta = so3::rotationError(R, Rf);
    if (delta.norm() > 3.0) continue;  // keep clear of the pi branch cut for finite differences
    const auto d = so3::rotationErrorDerivative(R, Rf, delta);
    const double h = 1e-7;
    const Vec3 fd = (so3::rotationError(so3::exp(h * w) * R, so3::exp(h * wf) * Rf) -
                     so3::rotationError(so3::exp(-h * w) * R, so3::exp(-h * wf) * Rf)) /
                    (2 * h);
    EXPECT_NEAR((fd - (d.d_omega * w + d.d_omega_f * wf)).norm(), 0.0, 1e-6);
  }
}

TEST(So3, InterpolationEndsAndMidpoint) {
  const Mat3 R0 = so3::rpy(0.2, -0.4, 1.0);
  const Mat3 R1 = so3::rpy(-1.0, 0.3, -0.5);
  EXPECT_TRUE(so3::interpolate(R0, R1, 0.0).isApprox(R0, 1e-13));
  EXPECT_TRUE(so3::interpolate(R0, R1, 1.0).isApprox(R1, 1e-12));
  const Mat3 Rm = so3::interpolate(R0, R1, 0.5);
  EXPECT_NEAR(so3::log(Rm * R0.transpose()).norm(), so3::log(R1 * Rm.transpose()).norm(), 1e-12);
}

TEST(So3, PoseComposeInverse) {
  Pose a{so3::rpy(0.1, 0.2, 0.3), Vec3(1, 2, 3)};
  Pose b{so3::rpy(-0.3, 0.5, 0.1), Vec3(-1, 0.5, 2)};
  const Pose c = a * b * b.inverse() * a.inverse();
  EXPECT_TRUE(c.R.isIdentity(1e-14));
  EXPECT_NEAR(c.p.norm(), 0.0, 1e-14);
  EXPECT_TRUE(so3::orthonormalize(a.R + 1e-6 * Mat3::Ones()).transpose().isApprox(
      so3::orthonormalize(a.R + 1e-6 * Mat3::Ones()).inverse(), 1e-12));
}

}  // namespace
}  // namespace ramo
