// Every trajectory derivative against central finite differences at seeded random
// points: eq. (1) (MotionModel), eq. (5) (frame), eq. (6) (position profile), sec. III-B
// (orientation profile w.r.t. s and w.r.t. the target).
#include <gtest/gtest.h>

#include <random>

#include "../support/trajectory_models.hpp"
#include "ramo/core/trajectory/trajectory.hpp"

namespace ramo::traj {
namespace {

constexpr int kSeeds = 200;

template <int K, int M>
MotionModel<K, M> makeModel(std::uint64_t seed) {
  MotionModel<K, M> mm;
  EXPECT_EQ(mm.load(test::syntheticModel(K, M, seed)), ModelStatus::kOk);
  return mm;
}

template <int K, int M>
void checkMotionModel(std::uint64_t seed) {
  const MotionModel<K, M> mm = makeModel<K, M>(seed);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> us(0.001, 0.999), uc(-2.0, 2.0);
  using VecM = Eigen::Matrix<double, M, 1>;
  const double h = 1e-6;
  for (int i = 0; i < kSeeds; ++i) {
    const double s = us(rng);
    VecM chi;
    for (int j = 0; j < M; ++j) chi(j) = uc(rng);
    MotionModelPoint<M> p, pp, pm;
    mm.evaluate(s, chi, p);
    mm.evaluate(s + h, chi, pp);
    mm.evaluate(s - h, chi, pm);
    EXPECT_LT(((pp.f - pm.f) / (2 * h) - p.df_ds).norm(), 1e-6 * (1.0 + p.df_ds.norm())) << "s=" << s;
    EXPECT_LT(((pp.df_ds - pm.df_ds) / (2 * h) - p.d2f_ds2).norm(), 1e-5 * (1.0 + p.d2f_ds2.norm())) << "s=" << s;
    EXPECT_LT(((pp.W - pm.W) / (2 * h) - p.dW_ds).norm(), 1e-6 * (1.0 + p.dW_ds.norm())) << "s=" << s;
    EXPECT_LT((mm.position(s, chi) - p.f).norm(), 1e-15);
    for (int j = 0; j < M; ++j) {
      VecM c1 = chi, c2 = chi;
      c1(j) += 1e-4;
      c2(j) -= 1e-4;
      MotionModelPoint<M> a, b;
      mm.evaluate(s, c1, a);
      mm.evaluate(s, c2, b);
      EXPECT_LT(((a.f - b.f) / 2e-4 - p.W.col(j)).norm(), 1e-10);
    }
  }
}

TEST(TrajectoryFd, MotionModelDerivatives) {
  checkMotionModel<20, 3>(1);
  checkMotionModel<100, 4>(2);
  checkMotionModel<7, 1>(3);
}

TEST(TrajectoryFd, FrameDerivativesIncludingNearParallel) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  constexpr int M = 3;
  using D = Eigen::Matrix<double, 3, 1 + M>;
  for (int i = 0; i < 2 * kSeeds; ++i) {
    const Vec3 d = Vec3(g(rng), g(rng), g(rng)).normalized();
    Vec3 t = Vec3(g(rng), g(rng), g(rng)) * 0.4;
    if (i % 4 == 1) t = 0.3 * d + 1e-3 * Vec3(g(rng), g(rng), g(rng));   // nearly parallel to d_aux
    if (i % 4 == 2) t = 1e-4 * Vec3(g(rng), g(rng), g(rng));             // almost zero tangent
    D dt;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 1 + M; ++c) dt(r, c) = g(rng);
    const double eps_t = 3e-4;
    DeformationFrame<M> f;
    deformationFrame<M>(d, t, dt, eps_t, f);
    ASSERT_TRUE(f.T.allFinite() && f.N.allFinite() && f.B.allFinite() && f.dN.allFinite() && f.dB.allFinite());
    EXPECT_LE(f.N.norm(), 1.0 + 1e-12);
    EXPECT_LE(f.B.norm(), 1.0 + 1e-12);
    EXPECT_NEAR(f.N.dot(f.T), 0.0, 1e-12);
    EXPECT_NEAR(f.B.dot(f.T), 0.0, 1e-12);
    // Directional finite difference along each column of dt: t(eps) = t + eps * dt.col(c).
    const double h = 1e-8 * std::max(t.norm(), eps_t);
    for (int c = 0; c < 1 + M; ++c) {
      DeformationFrame<M> fp, fm;
      deformationFrame<M>(d, t + h * dt.col(c), dt, eps_t, fp);
      deformationFrame<M>(d, t - h * dt.col(c), dt, eps_t, fm);
      const double scale = 1.0 + f.dN.col(c).norm() + f.dB.col(c).norm() + f.dT.col(c).norm();
      EXPECT_LT(((fp.T - fm.T) / (2 * h) - f.dT.col(c)).norm(), 1e-5 * scale) << i;
      EXPECT_LT(((fp.N - fm.N) / (2 * h) - f.dN.col(c)).norm(), 1e-5 * scale) << i;
      EXPECT_LT(((fp.B - fm.B) / (2 * h) - f.dB.col(c)).norm(), 1e-5 * scale) << i;
    }
  }
}

template <int K, int M, int H>
void checkPositionProfile(std::uint64_t seed) {
  const MotionModel<K, M> mm = makeModel<K, M>(seed);
  const LocalDeformation<H> def = LocalDeformation<H>::evenlySpaced(1.3);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> us(0.002, 0.998), uc(-1.5, 1.5), ua(-0.05, 0.05);
  using Chi = Eigen::Matrix<double, M + 2 * H, 1>;
  for (int i = 0; i < kSeeds; ++i) {
    const double s = us(rng);
    Chi chi;
    for (int j = 0; j < M; ++j) chi(j) = uc(rng);
    for (int j = M; j < M + 2 * H; ++j) chi(j) = ua(rng);
    PositionPoint<M, H> p, a, b;
    evaluatePosition(mm, def, s, chi, p);
    ASSERT_EQ(p.flags, 0) << "s=" << s;
    const double h = 1e-6;
    evaluatePosition(mm, def, s + h, chi, a);
    evaluatePosition(mm, def, s - h, chi, b);
    EXPECT_LT(((a.p - b.p) / (2 * h) - p.dp_ds).norm(), 2e-6 * (1.0 + p.dp_ds.norm())) << "s=" << s;
    for (int j = 0; j < M + 2 * H; ++j) {
      const double hc = 1e-6;
      Chi c1 = chi, c2 = chi;
      c1(j) += hc;
      c2(j) -= hc;
      evaluatePosition(mm, def, s, c1, a);
      evaluatePosition(mm, def, s, c2, b);
      EXPECT_LT(((a.p - b.p) / (2 * hc) - p.dp_dchi.col(j)).norm(), 1e-7 * (1.0 + p.dp_dchi.col(j).norm()))
          << "s=" << s << " column " << j;
    }
    // eq. (6): with zero amplitudes f_p = f_lm.
    Chi chi0 = chi;
    chi0.template tail<2 * H>().setZero();
    evaluatePosition(mm, def, s, chi0, a);
    EXPECT_LT((a.p - a.f_lm).norm(), 1e-15);
  }
}

TEST(TrajectoryFd, PositionProfileDerivatives) {
  checkPositionProfile<100, 4, 5>(21);
  checkPositionProfile<30, 2, 3>(22);
}

Mat3 randomRotation(std::mt19937_64& rng, double max_angle) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> ua(0.0, max_angle);
  return so3::exp(Vec3(g(rng), g(rng), g(rng)).normalized() * ua(rng));
}

TEST(TrajectoryFd, OrientationProfileDerivatives) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> us(0.001, 0.999);
  for (int i = 0; i < kSeeds; ++i) {
    OrientationProfile op;
    const Mat3 R0 = randomRotation(rng, 3.1);
    const Mat3 RG = randomRotation(rng, 2.8) * R0;  // relative angle up to 2.8 rad
    op.setStart(R0);
    op.setTarget(RG);
    const double s = us(rng);
    OrientationPoint p, a, b;
    op.evaluate(s, p);
    const double h = 1e-6;
    op.evaluate(s + h, a);
    op.evaluate(s - h, b);
    EXPECT_LT((so3::log(a.R * b.R.transpose()) / (2 * h) - p.omega_s).norm(), 1e-7) << i;
    for (int c = 0; c < 3; ++c) {
      OrientationProfile opp = op, opm = op;
      const double e = 1e-6;
      opp.setTarget(so3::exp(e * Vec3::Unit(c)) * RG);
      opm.setTarget(so3::exp(-e * Vec3::Unit(c)) * RG);
      opp.evaluate(s, a);
      opm.evaluate(s, b);
      EXPECT_LT((so3::log(a.R * b.R.transpose()) / (2 * e) - p.d_target.col(c)).norm(), 1e-6) << i << " col " << c;
    }
  }
}

TEST(TrajectoryFd, FullEvaluationMatchesParts) {
  const MotionModel<100, 4> mm = makeModel<100, 4>(41);
  const auto def = LocalDeformation<5>::evenlySpaced();
  OrientationProfile op;
  op.setStart(so3::rotX(M_PI));
  op.setTarget(so3::rotZ(0.4) * so3::rotX(M_PI));
  Eigen::Matrix<double, 14, 1> chi = Eigen::Matrix<double, 14, 1>::Constant(0.01);
  TrajectoryPoint<4, 5> tp;
  evaluateTrajectory(mm, def, op, 0.37, chi, tp);
  PositionPoint<4, 5> pp;
  evaluatePosition(mm, def, 0.37, chi, pp);
  OrientationPoint o;
  op.evaluate(0.37, o);
  EXPECT_EQ(tp.position.p, pp.p);
  EXPECT_EQ(tp.position.dp_dchi, pp.dp_dchi);
  EXPECT_EQ(tp.orientation.R, o.R);
  EXPECT_EQ(tp.orientation.d_target, o.d_target);
}

}  // namespace
}  // namespace ramo::traj
