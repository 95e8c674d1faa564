// Self-test: the guard must see every kind of heap allocation, or the zero-allocation
// tests that rely on it prove nothing.
#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "alloc_guard.hpp"

namespace {

TEST(AllocGuard, CountsOperatorNew) {
  ramo::test::AllocGuard g;
  auto p = std::make_unique<int>(3);
  EXPECT_EQ(g.allocations(), 1);
  EXPECT_EQ(*p, 3);
}

TEST(AllocGuard, CountsMallocAndVectorGrowth) {
  ramo::test::AllocGuard g;
  void* volatile p = std::malloc(64);
  std::free(p);
  std::vector<double> v;
  v.reserve(100);
  EXPECT_EQ(g.allocations(), 2);
  EXPECT_GE(g.bytes(), 64u + 800u);
}

#if !defined(RAMO_ALLOC_CHECK)
// In the alloc-check build Eigen would assert instead (that is its own proof).
TEST(AllocGuard, CountsEigenDynamicMatrix) {
  ramo::test::AllocGuard g;
  Eigen::MatrixXd m = Eigen::MatrixXd::Identity(7, 7);
  EXPECT_GE(g.allocations(), 1);
  EXPECT_DOUBLE_EQ(m.trace(), 7.0);
}
#endif

TEST(AllocGuard, ZeroForStackWork) {
  ramo::test::AllocGuard g;
  Eigen::Matrix<double, 6, 7> J = Eigen::Matrix<double, 6, 7>::Constant(1.0);
  double s = J.sum();
  EXPECT_EQ(g.allocations(), 0);
  EXPECT_DOUBLE_EQ(s, 42.0);
}

TEST(AllocGuard, NestedGuardsCountIndependently) {
  ramo::test::AllocGuard outer;
  auto a = std::make_unique<int>(1);
  {
    ramo::test::AllocGuard inner;
    auto b = std::make_unique<int>(2);
    EXPECT_EQ(inner.allocations(), 1);
  }
  EXPECT_EQ(outer.allocations(), 2);
}

}  // namespace
