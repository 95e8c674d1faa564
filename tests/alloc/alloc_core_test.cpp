// The core's per-cycle computations allocate nothing.
#include <gtest/gtest.h>

#include "../support/chains.hpp"
#include "alloc_guard.hpp"
#include "ramo/core/chain.hpp"

namespace ramo {
namespace {

TEST(AllocCore, KinematicsAndJacobianAllocateNothing) {
  Chain<7> c;
  ASSERT_EQ(buildChain(test::mixedSevenDescription(), c), ChainStatus::kOk);
  ChainData<7> d;
  Chain<7>::Jacobian J;
  Chain<7>::VecJ q = Chain<7>::VecJ::Constant(0.3);
  double acc = 0.0;
  test::AllocGuard g;
  for (int i = 0; i < 100; ++i) {
    q[i % 7] += 0.01;
    forwardKinematics(c, d, q);
    toolJacobian(d, c, J);
    acc += J.sum() + so3::log(d.tool.R).norm();
  }
  EXPECT_EQ(g.allocations(), 0);
  EXPECT_TRUE(std::isfinite(acc));
}

}  // namespace
}  // namespace ramo
