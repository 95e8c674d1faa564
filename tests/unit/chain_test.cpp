#include <gtest/gtest.h>

#include <random>

#include "../support/chains.hpp"
#include "ramo/core/chain.hpp"

namespace ramo {
namespace {

template <int NJ>
void checkJacobianAgainstFiniteDifferences(const Chain<NJ>& chain, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  ChainData<NJ> data, dp, dm;
  for (int trial = 0; trial < 200; ++trial) {
    typename Chain<NJ>::VecJ q;
    for (int i = 0; i < NJ; ++i) q[i] = std::uniform_real_distribution<double>(chain.lower[i], chain.upper[i])(rng);
    forwardKinematics(chain, data, q);
    typename Chain<NJ>::Jacobian J;
    for (int body = 1; body <= NJ; ++body) {
      const Vec3 local(0.03 * body, -0.02, 0.05);
      const Vec3 point = data.body[static_cast<std::size_t>(body)] * local;
      pointJacobian(data, chain, body, point, J);
      Eigen::Matrix<double, 3, NJ> Jv;
      pointJacobianLinear(data, chain, body, point, Jv);
      EXPECT_TRUE(Jv.isApprox(J.template topRows<3>(), 1e-15));
      const double h = 1e-6;
      for (int j = 0; j < NJ; ++j) {
        typename Chain<NJ>::VecJ qp = q, qm = q;
        qp[j] += h;
        qm[j] -= h;
        forwardKinematics(chain, dp, qp);
        forwardKinematics(chain, dm, qm);
        const auto b = static_cast<std::size_t>(body);
        const Vec3 v = (dp.body[b] * local - dm.body[b] * local) / (2 * h);
        const Vec3 w = so3::log(dp.body[b].R * dm.body[b].R.transpose()) / (2 * h);
        EXPECT_NEAR((v - J.template block<3, 1>(0, j)).norm(), 0.0, 1e-8) << "body " << body << " joint " << j;
        EXPECT_NEAR((w - J.template block<3, 1>(3, j)).norm(), 0.0, 1e-8) << "body " << body << " joint " << j;
      }
    }
  }
}

TEST(Chain, Ur10eJacobianMatchesFiniteDifferences) {
  Chain<6> c;
  ASSERT_EQ(buildChain(test::ur10eDescription(), c), ChainStatus::kOk);
  checkJacobianAgainstFiniteDifferences(c, 11);
}

TEST(Chain, MixedAxesAndPrismaticJacobianMatchesFiniteDifferences) {
  Chain<7> c;
  ASSERT_EQ(buildChain(test::mixedSevenDescription(), c), ChainStatus::kOk);
  checkJacobianAgainstFiniteDifferences(c, 12);
}

TEST(Chain, Ur10eZeroConfigurationMatchesDhClosedForm) {
  Chain<6> c;
  ASSERT_EQ(buildChain(test::ur10eDescription(), c), ChainStatus::kOk);
  ChainData<6> d;
  forwardKinematics(c, d, Chain<6>::VecJ::Zero());
  // UR zero pose: x = a2 + a3, y = -(d4 + d6), z = d1 - d5 (published forward kinematics).
  EXPECT_NEAR(d.tip.p.x(), -0.6127 - 0.57155, 1e-12);
  EXPECT_NEAR(d.tip.p.y(), -(0.17415 + 0.11655), 1e-12);
  EXPECT_NEAR(d.tip.p.z(), 0.1807 - 0.11985, 1e-12);
}

TEST(Chain, ToolOffsetIsApplied) {
  Chain<6> c;
  ASSERT_EQ(buildChain(test::ur10eDescription(), c), ChainStatus::kOk);
  c.tool.p = Vec3(0, 0, 0.2);
  ChainData<6> d;
  Chain<6>::VecJ q;
  q << 0.1, -1.0, 1.2, -0.4, 0.3, 0.9;
  forwardKinematics(c, d, q);
  EXPECT_NEAR((d.tool.p - (d.tip.p + 0.2 * d.tip.R.col(2))).norm(), 0.0, 1e-14);
}

TEST(Chain, RejectsWrongJointCount) {
  Chain<7> c;
  EXPECT_EQ(buildChain(test::ur10eDescription(), c), ChainStatus::kJointCountMismatch);
}

TEST(Chain, RejectsBadAxisAndLimits) {
  Chain<6> c;
  auto d = test::ur10eDescription();
  d.joints[2].axis = Vec3::Zero();
  EXPECT_EQ(buildChain(d, c), ChainStatus::kBadAxis);
  d = test::ur10eDescription();
  d.joints[1].limits.lower = 1.0;
  d.joints[1].limits.upper = -1.0;
  EXPECT_EQ(buildChain(d, c), ChainStatus::kBadLimits);
  d = test::ur10eDescription();
  d.joints[4].limits.velocity = 0.0;
  EXPECT_EQ(buildChain(d, c), ChainStatus::kBadLimits);
  EXPECT_STRNE(toString(ChainStatus::kBadLimits), "");
}

}  // namespace
}  // namespace ramo
