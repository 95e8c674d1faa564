// FixedVector<T, N>: capacity, refusal when full, order, clear and reuse, constexpr use.
#include <gtest/gtest.h>

#include <numeric>
#include <type_traits>

#include "ramo/core/fixed_vector.hpp"
#include "ramo/core/so3.hpp"

namespace ramo {
namespace {

// Usable in constant expressions: filled past its capacity at compile time.
constexpr int compileTimeSum() {
  FixedVector<int, 3> v;
  int refused = 0;
  for (int i = 1; i <= 5; ++i) refused += v.push_back(i) ? 0 : 1;
  int sum = 0;
  for (int x : v) sum += x;
  return 10 * sum + refused;  // 1 + 2 + 3 kept, 4 and 5 refused
}
static_assert(compileTimeSum() == 62);
static_assert(FixedVector<double, 7>::capacity() == 7 && FixedVector<double, 7>::kCapacity == 7);
static_assert(sizeof(FixedVector<double, 4>) == 4 * sizeof(double) + sizeof(std::size_t), "in place, no pointer");

TEST(FixedVector, StartsEmpty) {
  const FixedVector<int, 4> v;
  EXPECT_TRUE(v.empty());
  EXPECT_FALSE(v.full());
  EXPECT_EQ(v.size(), 0u);
  EXPECT_EQ(v.begin(), v.end());
}

TEST(FixedVector, PushBackKeepsOrderUntilFullThenRefusesWithoutChange) {
  FixedVector<int, 3> v;
  EXPECT_TRUE(v.push_back(7));
  EXPECT_TRUE(v.push_back(8));
  EXPECT_FALSE(v.full());
  EXPECT_TRUE(v.push_back(9));
  EXPECT_TRUE(v.full());
  EXPECT_FALSE(v.push_back(10));
  EXPECT_FALSE(v.push_back(11));
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], 7);
  EXPECT_EQ(v[1], 8);
  EXPECT_EQ(v[2], 9);
  EXPECT_EQ(v.end() - v.begin(), 3);
  EXPECT_EQ(v.data(), v.begin());
}

TEST(FixedVector, ElementsAreWritableAndIterationCoversOnlyTheSize) {
  FixedVector<int, 5> v;
  for (int i = 0; i < 4; ++i) ASSERT_TRUE(v.push_back(i));
  v[2] = 40;
  for (int& x : v) x += 1;
  const FixedVector<int, 5>& c = v;
  EXPECT_EQ(std::accumulate(c.begin(), c.end(), 0), 1 + 2 + 41 + 4);
}

TEST(FixedVector, ClearEmptiesAndReuseShowsNoOldElement) {
  FixedVector<int, 3> v;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(v.push_back(100 + i));
  v.clear();
  EXPECT_TRUE(v.empty());
  EXPECT_EQ(v.begin(), v.end());
  ASSERT_TRUE(v.push_back(5));
  ASSERT_EQ(v.size(), 1u);
  int seen = 0;
  for (int x : v) seen += x;
  EXPECT_EQ(seen, 5);
  EXPECT_TRUE(v.push_back(6) && v.push_back(7));
  EXPECT_FALSE(v.push_back(8));
}

TEST(FixedVector, CopiesAreIndependentValues) {
  FixedVector<Vec3, 2> a;
  ASSERT_TRUE(a.push_back(Vec3(1.0, 2.0, 3.0)));
  FixedVector<Vec3, 2> b = a;
  b[0].x() = -1.0;
  ASSERT_TRUE(b.push_back(Vec3::Zero()));
  EXPECT_EQ(a.size(), 1u);
  EXPECT_EQ(a[0], Vec3(1.0, 2.0, 3.0));
  EXPECT_EQ(b.size(), 2u);
  EXPECT_EQ(b[0].x(), -1.0);
}

}  // namespace
}  // namespace ramo
