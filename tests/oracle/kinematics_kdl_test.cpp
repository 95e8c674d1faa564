// Oracle: ramo's FK and Jacobian against orocos-kdl on both shipped robots.
#include <gtest/gtest.h>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>

#include "../support/kdl_from_urdf.hpp"
#include "../support/robots.hpp"
#include "ramo/config/urdf_loader.hpp"

namespace ramo {
namespace {

template <int NJ>
void compareWithKdl(const std::string& rel, const std::string& base, const std::string& tip, std::uint64_t seed) {
  const std::string path = test::sourcePath(rel);
  const Chain<NJ> chain = config::loadChain<NJ>(path, base, tip);
  const KDL::Chain kchain = test::kdlChainFromUrdf(path, base, tip);
  ASSERT_EQ(kchain.getNrOfJoints(), static_cast<unsigned>(NJ));
  KDL::ChainFkSolverPos_recursive fk(kchain);
  KDL::ChainJntToJacSolver jac(kchain);
  std::mt19937_64 rng(seed);
  ChainData<NJ> data;
  typename Chain<NJ>::Jacobian J;
  KDL::JntArray kq(NJ);
  KDL::Frame kf;
  KDL::Jacobian kj(NJ);
  double worst = 0.0;
  for (int trial = 0; trial < 1000; ++trial) {
    const auto q = test::randomConfiguration(chain, rng);
    for (int i = 0; i < NJ; ++i) kq(static_cast<unsigned>(i)) = q[i];
    forwardKinematics(chain, data, q);
    pointJacobian(data, chain, NJ, data.tip.p, J);
    ASSERT_GE(fk.JntToCart(kq, kf), 0);
    ASSERT_GE(jac.JntToJac(kq, kj), 0);
    for (int r = 0; r < 3; ++r) {
      worst = std::max(worst, std::abs(data.tip.p[r] - kf.p(r)));
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(data.tip.R(r, c) - kf.M(r, c)));
    }
    for (int r = 0; r < 6; ++r) {
      for (int c = 0; c < NJ; ++c) {
        worst = std::max(worst, std::abs(J(r, c) - kj(static_cast<unsigned>(r), static_cast<unsigned>(c))));
      }
    }
  }
  EXPECT_LE(worst, 1e-10) << rel;
}

TEST(KinematicsOracle, Ur10eAgreesWithKdl) { compareWithKdl<6>("config/robots/ur10e.urdf", "base_link", "flange", 21); }
TEST(KinematicsOracle, PandaAgreesWithKdl) {
  compareWithKdl<7>("config/robots/panda.urdf", "panda_link0", "panda_link8", 22);
}

}  // namespace
}  // namespace ramo
