// Run-time trajectory model: spline through the samples, load checks, clamping, bumps,
// degenerate frames (zero tangent, tangent parallel to d_aux), orientation end points.
#include <gtest/gtest.h>

#include "../support/trajectory_models.hpp"
#include "ramo/core/trajectory/trajectory.hpp"

namespace ramo::traj {
namespace {

TEST(MotionModel, InterpolatesTheSamplesAndIsC2) {
  const LearnedModel lm = test::syntheticModel(25, 2);
  MotionModel<25, 2> mm;
  ASSERT_EQ(mm.load(lm), ModelStatus::kOk);
  const Eigen::Vector2d chi(0.7, -1.3);
  for (int k = 0; k < 25; ++k) {
    Vec3 expected = lm.mean.row(k).transpose();
    for (int j = 0; j < 2; ++j) expected += chi(j) * lm.basis.block<3, 1>(3 * k, j);
    MotionModelPoint<2> p;
    mm.evaluate(lm.samples(k), chi, p);
    EXPECT_LT((p.f - expected).norm(), 1e-14) << k;
    EXPECT_LT((p.W - Eigen::Matrix<double, 3, 2>(lm.basis.block<3, 2>(3 * k, 0))).norm(), 1e-14);
  }
  // Continuity of f, f', f'' across an interior knot.
  const double s = lm.samples(10), e = 1e-9;
  MotionModelPoint<2> a, b;
  mm.evaluate(s - e, chi, a);
  mm.evaluate(s + e, chi, b);
  EXPECT_LT((a.df_ds - b.df_ds).norm(), 1e-6);
  EXPECT_LT((a.d2f_ds2 - b.d2f_ds2).norm(), 1e-5);
  // Natural end conditions.
  mm.evaluate(0.0, chi, a);
  EXPECT_LT(a.d2f_ds2.norm(), 1e-10);
}

TEST(MotionModel, ReproducesAStraightLineExactlyAndNonUniformKnots) {
  LearnedModel lm = test::syntheticModel(6, 1);
  lm.samples << 0.0, 0.1, 0.15, 0.5, 0.8, 1.0;
  for (int k = 0; k < 6; ++k) {
    lm.mean.row(k) = (Vec3(0.1, 0.2, 0.3) + lm.samples(k) * Vec3(0.4, -0.2, 0.1)).transpose();
    lm.basis.block<3, 1>(3 * k, 0) = lm.samples(k) * Vec3(0.0, 0.0, 0.05);
  }
  MotionModel<6, 1> mm;
  ASSERT_EQ(mm.load(lm), ModelStatus::kOk);
  for (double s = 0.0; s <= 1.0; s += 0.0137) {
    MotionModelPoint<1> p;
    mm.evaluate(s, Eigen::Matrix<double, 1, 1>(2.0), p);
    EXPECT_LT((p.f - (Vec3(0.1, 0.2, 0.3) + s * Vec3(0.4, -0.2, 0.2))).norm(), 1e-14) << s;
    EXPECT_LT((p.df_ds - Vec3(0.4, -0.2, 0.2)).norm(), 1e-13) << s;
  }
}

TEST(MotionModel, ClampsSOutsideTheUnitInterval) {
  MotionModel<20, 2> mm;
  ASSERT_EQ(mm.load(test::syntheticModel(20, 2)), ModelStatus::kOk);
  MotionModelPoint<2> p, end;
  const Eigen::Vector2d chi(0.1, 0.2);
  mm.evaluate(1.0, chi, end);
  EXPECT_EQ(end.flags, 0);
  mm.evaluate(1.2, chi, p);
  EXPECT_EQ(p.flags, kFlagClamped);
  EXPECT_EQ(p.f, end.f);
  EXPECT_EQ(p.df_ds, end.df_ds);
  mm.evaluate(std::nan(""), chi, p);
  EXPECT_EQ(p.flags, kFlagClamped);
  EXPECT_TRUE(p.f.allFinite());
  mm.evaluate(-0.5, chi, p);
  EXPECT_EQ(p.s, 0.0);
}

TEST(MotionModel, LoadRefusesBadData) {
  const LearnedModel good = test::syntheticModel(10, 2);
  MotionModel<10, 2> mm;
  MotionModel<11, 2> wrong_k;
  MotionModel<10, 3> wrong_m;
  EXPECT_EQ(wrong_k.load(good), ModelStatus::kSampleCountMismatch);
  EXPECT_EQ(wrong_m.load(good), ModelStatus::kLatentCountMismatch);
  LearnedModel b = good;
  b.samples(3) = b.samples(2);
  EXPECT_EQ(mm.load(b), ModelStatus::kBadSamples);
  b = good;
  b.samples(9) = 0.9;
  EXPECT_EQ(mm.load(b), ModelStatus::kBadSamples);
  b = good;
  b.basis(4, 1) = std::nan("");
  EXPECT_EQ(mm.load(b), ModelStatus::kNotFinite);
  b = good;
  b.d_aux.setZero();
  EXPECT_EQ(mm.load(b), ModelStatus::kBadAuxDirection);
  EXPECT_FALSE(mm.loaded());
  b = good;
  b.d_aux *= 3.0;
  EXPECT_EQ(mm.load(b), ModelStatus::kOk);
  EXPECT_NEAR(mm.dAux().norm(), 1.0, 1e-15);
  EXPECT_STRNE(toString(ModelStatus::kBadSamples), "ok");
}

TEST(LocalDeformation, BumpIsOrderFourCompactAndC1) {
  double a = 0, da = 0;
  bump(0.5, 0.5, 0.2, a, da);
  EXPECT_DOUBLE_EQ(a, 1.0);
  EXPECT_NEAR(da, 0.0, 1e-12);
  bump(0.4, 0.5, 0.2, a, da);
  EXPECT_EQ(a, 0.0);
  bump(0.61, 0.5, 0.2, a, da);
  EXPECT_EQ(a, 0.0);
  // eq. (3) literally: 16 s_h^4 - 32 s_h^3 + 16 s_h^2.
  const double sh = 0.3;
  bump(0.4 + sh * 0.2, 0.5, 0.2, a, da);
  EXPECT_NEAR(a, 16 * std::pow(sh, 4) - 32 * std::pow(sh, 3) + 16 * sh * sh, 1e-14);
  bump(0.4 + 1e-6, 0.5, 0.2, a, da);
  EXPECT_LT(std::abs(da), 1e-3);  // derivative vanishes at the edges (C^1)
  LocalDeformation<3> d;
  EXPECT_EQ(d.configure({0.2, 0.5, 0.8}, {0.3, 0.0, 0.3}), DeformationStatus::kBadWidth);
  EXPECT_EQ(d.configure({0.2, std::nan(""), 0.8}, {0.3, 0.3, 0.3}), DeformationStatus::kBadCentre);
  EXPECT_EQ(d.configure({0.2, 0.5, 0.8}, {0.3, 0.3, 0.3}), DeformationStatus::kOk);
}

// A straight mean along d_aux: the tangent is parallel to d_aux everywhere.
LearnedModel straightModel(const Vec3& dir, const Vec3& d_aux) {
  LearnedModel lm = test::syntheticModel(10, 1);
  for (int k = 0; k < 10; ++k) {
    lm.mean.row(k) = (lm.samples(k) * 0.4 * dir).transpose();
    lm.basis.block<3, 1>(3 * k, 0) = lm.samples(k) * Vec3(0.0, 0.1, 0.0);
  }
  lm.d_aux = d_aux;
  return lm;
}

TEST(LocalDeformation, TangentParallelToDauxFadesNoNaN) {
  MotionModel<10, 1> mm;
  ASSERT_EQ(mm.load(straightModel(Vec3::UnitZ(), Vec3::UnitZ())), ModelStatus::kOk);
  const auto def = LocalDeformation<2>::evenlySpaced();
  Eigen::Matrix<double, 5, 1> chi;
  chi << 0.0, 0.05, 0.05, 0.05, 0.05;
  PositionPoint<1, 2> p;
  evaluatePosition(mm, def, 1.0 / 3.0, chi, p);
  EXPECT_TRUE(p.p.allFinite() && p.dp_ds.allFinite() && p.dp_dchi.allFinite());
  EXPECT_TRUE(p.flags & kFlagNearParallel);
  EXPECT_LT(p.N.norm(), 1e-12);  // exactly parallel: no normal, the bumps do nothing
  EXPECT_LT((p.p - p.f_lm).norm(), 1e-12);
  // Tilting the tangent away from d_aux through chi_lm (basis along y): N grows
  // continuously from zero, never flips discontinuously and never becomes NaN.
  double prev = 0.0;
  for (double c = 0.0; c <= 0.1; c += 0.0005) {
    chi(0) = c;
    evaluatePosition(mm, def, 1.0 / 3.0, chi, p);
    ASSERT_TRUE(p.p.allFinite() && p.dp_dchi.allFinite());
    EXPECT_LE(p.N.norm(), 1.0 + 1e-12);
    EXPECT_GE(p.N.norm() + 1e-12, prev);
    prev = p.N.norm();
  }
  EXPECT_GT(prev, 0.999);  // at ~14 deg from d_aux the frame is unit again
  EXPECT_EQ(p.flags, 0);
}

TEST(LocalDeformation, ZeroTangentFadesNoNaN) {
  MotionModel<10, 1> mm;
  LearnedModel lm = straightModel(Vec3::UnitX(), Vec3::UnitZ());
  for (int k = 0; k < 10; ++k) lm.basis.block<3, 1>(3 * k, 0) = lm.samples(k) * Vec3(-0.4, 0.0, 0.0);
  ASSERT_EQ(mm.load(lm), ModelStatus::kOk);
  const auto def = LocalDeformation<2>::evenlySpaced();
  Eigen::Matrix<double, 5, 1> chi;
  chi << 1.0, 0.05, 0.05, 0.05, 0.05;  // chi_lm = 1 cancels the mean: a path that does not move
  PositionPoint<1, 2> p;
  evaluatePosition(mm, def, 0.3, chi, p);
  EXPECT_TRUE(p.flags & kFlagTangentSmall);
  EXPECT_TRUE(p.p.allFinite() && p.dp_ds.allFinite() && p.dp_dchi.allFinite());
  EXPECT_LT(p.T.norm(), 1e-9);
  EXPECT_LT((p.p - p.f_lm).norm(), 1e-9);
}

TEST(OrientationProfile, EndPointsAndZeroTargetMap) {
  OrientationProfile op;
  const Mat3 R0 = so3::rpy(0.3, -0.2, 1.0), RG = so3::rpy(-0.5, 0.4, 2.0);
  op.setStart(R0);
  op.setTarget(RG);
  OrientationPoint p;
  op.evaluate(0.0, p);
  EXPECT_LT((p.R - R0).norm(), 1e-14);
  EXPECT_LT(p.d_target.norm(), 1e-15);
  op.evaluate(1.0, p);
  EXPECT_LT((p.R - RG).norm(), 1e-12);
  EXPECT_LT((p.d_target - Mat3::Identity()).norm(), 1e-12);
  op.evaluate(0.5, p);
  EXPECT_LT((p.R - so3::interpolate(R0, RG, 0.5)).norm(), 1e-14);
  EXPECT_LT((p.omega_s - so3::log(RG * R0.transpose())).norm(), 1e-14);
  op.evaluate(1.5, p);
  EXPECT_EQ(p.flags, kFlagClamped);
  // Same start and target: constant orientation, finite maps.
  op.setTarget(R0);
  op.evaluate(0.4, p);
  EXPECT_LT((p.R - R0).norm(), 1e-14);
  EXPECT_TRUE(p.d_target.allFinite());
  EXPECT_LT((p.d_target - 0.4 * Mat3::Identity()).norm(), 1e-14);
}

}  // namespace
}  // namespace ramo::traj
