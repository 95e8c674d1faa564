// CloudIndex against brute force on seeded random clouds; gradients against finite differences.
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <vector>

#include "ramo/core/collision/cloud_index.hpp"

namespace ramo::collision {
namespace {

constexpr int kCap = 32768;
using Index = CloudIndex<kCap>;

std::vector<Vec3> randomCloud(std::mt19937_64& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  std::vector<Vec3> pts(static_cast<std::size_t>(n));
  for (auto& p : pts) p = Vec3(u(rng), u(rng), 0.5 * u(rng));
  return pts;
}

bool bruteNearest(const std::vector<Vec3>& pts, const Vec3& c, double max_dist, Vec3& best, double& best_d2) {
  best_d2 = max_dist * max_dist;
  bool found = false;
  for (const Vec3& p : pts) {
    const double d2 = (c - p).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best = p;
      found = true;
    }
  }
  return found;
}

void expectSameAsBrute(const Index& idx, const std::vector<Vec3>& pts, std::mt19937_64& rng, int queries, double scale,
                       double max_dist) {
  std::uniform_real_distribution<double> u(-1.3 * scale, 1.3 * scale);
  for (int k = 0; k < queries; ++k) {
    const Vec3 c(u(rng), u(rng), u(rng));
    Vec3 pb = Vec3::Zero(), pk = Vec3::Zero();
    double db = 0, dk = 0;
    const bool fb = bruteNearest(pts, c, max_dist, pb, db);
    const bool fk = idx.nearest(c, max_dist, pk, dk);
    ASSERT_EQ(fb, fk) << "query " << k;
    if (fb) {
      EXPECT_NEAR(db, dk, 1e-15) << "query " << k;  // FMA contraction (aarch64) may change the last bit
      EXPECT_EQ(pb, pk) << "query " << k;
    }
  }
}

TEST(CloudIndex, MatchesBruteForceOnRandomClouds) {
  std::mt19937_64 rng(42);
  auto idx = std::make_unique<Index>();
  for (int n : {1, 2, 7, 8, 9, 17, 100, 1000, 5000, 20000}) {
    const auto pts = randomCloud(rng, n, 0.5);
    ASSERT_EQ(idx->build(pts.data(), n), CloudBuildStatus::kOk);
    ASSERT_EQ(idx->size(), n);
    expectSameAsBrute(*idx, pts, rng, 300, 0.5, 1e9);   // unbounded nearest
    expectSameAsBrute(*idx, pts, rng, 300, 0.5, 0.05);  // within an influence distance
  }
}

TEST(CloudIndex, DegenerateCloudsDuplicatesAndPlanes) {
  std::mt19937_64 rng(7);
  auto idx = std::make_unique<Index>();
  std::vector<Vec3> same(1000, Vec3(0.1, 0.2, 0.3));
  ASSERT_EQ(idx->build(same.data(), 1000), CloudBuildStatus::kOk);
  expectSameAsBrute(*idx, same, rng, 50, 0.5, 1e9);
  auto plane = randomCloud(rng, 3000, 0.5);
  for (auto& p : plane) p.z() = 0.25;
  ASSERT_EQ(idx->build(plane.data(), 3000), CloudBuildStatus::kOk);
  expectSameAsBrute(*idx, plane, rng, 300, 0.5, 0.1);
  // A grid with many exact ties in every coordinate.
  std::vector<Vec3> grid;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int k = 0; k < 10; ++k) grid.emplace_back(0.01 * i, 0.01 * j, 0.01 * k);
  ASSERT_EQ(idx->build(grid.data(), static_cast<int>(grid.size())), CloudBuildStatus::kOk);
  std::uniform_real_distribution<double> u(-0.05, 0.25);
  for (int q = 0; q < 300; ++q) {
    const Vec3 c(u(rng), u(rng), u(rng));
    Vec3 pb, pk;
    double db = 0, dk = 0;
    ASSERT_EQ(bruteNearest(grid, c, 1.0, pb, db), idx->nearest(c, 1.0, pk, dk));
    EXPECT_NEAR(db, dk, 1e-15);  // ties may pick another point at the same distance
  }
}

TEST(CloudIndex, EmptyNonFiniteAndCapacity) {
  auto idx = std::make_unique<CloudIndex<16>>();
  Vec3 p;
  double d2 = 0;
  EXPECT_FALSE(idx->nearest(Vec3::Zero(), 10.0, p, d2));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Vec3> pts{{0, 0, 1}, {nan, 0, 0}, {0, inf, 0}, {0, 0, 2}};
  ASSERT_EQ(idx->build(pts.data(), 4), CloudBuildStatus::kOk);
  EXPECT_EQ(idx->size(), 2);
  EXPECT_EQ(idx->skipped(), 2);
  ASSERT_TRUE(idx->nearest(Vec3::Zero(), 10.0, p, d2));
  EXPECT_EQ(p, Vec3(0, 0, 1));
  EXPECT_FALSE(idx->nearest(Vec3::Zero(), 0.5, p, d2));  // pruned by the influence distance
  std::vector<Vec3> many(17, Vec3::Ones());
  EXPECT_EQ(idx->build(many.data(), 17), CloudBuildStatus::kOverCapacity);
  EXPECT_EQ(idx->size(), 0);
  EXPECT_EQ(idx->build(many.data(), 16), CloudBuildStatus::kOk);
  EXPECT_EQ(idx->size(), 16);
}

TEST(CloudIndex, SphereDistanceAndGradient) {
  std::mt19937_64 rng(3);
  auto idx = std::make_unique<Index>();
  const auto pts = randomCloud(rng, 2000, 0.5);
  ASSERT_EQ(idx->build(pts.data(), 2000), CloudBuildStatus::kOk);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  int checked = 0;
  for (int k = 0; k < 200; ++k) {
    const WorldSphere s{Vec3(u(rng), u(rng), u(rng)), 0.03};
    Proximity pr;
    if (!idx->query(s, 0.1, pr)) continue;
    ++checked;
    EXPECT_NEAR(pr.distance, (s.centre - pr.point).norm() - s.radius, 1e-15);
    EXPECT_LT(pr.distance, 0.1);
    EXPECT_NEAR(pr.gradient.norm(), 1.0, 1e-12);
    // Finite differences of d(c) (the nearest point is locally constant away from ties).
    const double h = 1e-7;
    for (int i = 0; i < 3; ++i) {
      WorldSphere sp = s, sm = s;
      sp.centre[i] += h;
      sm.centre[i] -= h;
      Proximity a, b;
      ASSERT_TRUE(idx->query(sp, 0.2, a));
      ASSERT_TRUE(idx->query(sm, 0.2, b));
      if (a.point != pr.point || b.point != pr.point) continue;  // a Voronoi boundary: skip
      EXPECT_NEAR((a.distance - b.distance) / (2 * h), pr.gradient[i], 1e-6);
    }
  }
  EXPECT_GT(checked, 50);
  // Centre on a point: degenerate, unit gradient.
  Proximity pr;
  ASSERT_TRUE(idx->query(WorldSphere{pts[5], 0.02}, 0.1, pr));
  EXPECT_TRUE(pr.degenerate);
  EXPECT_DOUBLE_EQ(pr.distance, -0.02);
  EXPECT_NEAR(pr.gradient.norm(), 1.0, 1e-15);
}

TEST(CloudIndex, BatchEqualsSingle) {
  std::mt19937_64 rng(11);
  auto idx = std::make_unique<Index>();
  const auto pts = randomCloud(rng, 4000, 0.5);
  ASSERT_EQ(idx->build(pts.data(), 4000), CloudBuildStatus::kOk);
  std::array<WorldSphere, 20> s;
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (auto& x : s) x = WorldSphere{Vec3(u(rng), u(rng), u(rng)), 0.02};
  std::array<Proximity, 20> out;
  const int found = idx->queryBatch(s.data(), 20, 0.05, out.data());
  int expect = 0;
  for (std::size_t i = 0; i < 20; ++i) {
    Proximity one;
    const bool f = idx->query(s[i], 0.05, one);
    expect += f ? 1 : 0;
    ASSERT_EQ(f, out[i].found);
    if (f) { EXPECT_EQ(one.point, out[i].point); }
  }
  EXPECT_EQ(found, expect);
}

TEST(CloudIndexExchange, HandsOverPublishedSlotsOnly) {
  CloudIndexExchange<64> x;
  EXPECT_EQ(x.acquire().size(), 0);
  EXPECT_FALSE(x.hasNew());
  std::vector<Vec3> pts(10, Vec3(1, 2, 3));
  auto& b = x.back();
  ASSERT_EQ(b.build(pts.data(), 10), CloudBuildStatus::kOk);
  b.setStamp(1);
  EXPECT_EQ(x.acquire().size(), 0);  // not published yet
  x.publish();
  EXPECT_TRUE(x.hasNew());
  const auto& a = x.acquire();
  EXPECT_EQ(a.size(), 10);
  EXPECT_EQ(a.stamp(), 1u);
  EXPECT_NE(&x.back(), &a);
  // Two publishes before one acquire: the consumer gets the newest.
  for (std::uint64_t s = 2; s <= 3; ++s) {
    auto& bb = x.back();
    ASSERT_EQ(bb.build(pts.data(), static_cast<int>(s)), CloudBuildStatus::kOk);
    bb.setStamp(s);
    x.publish();
  }
  EXPECT_EQ(x.acquire().stamp(), 3u);
  EXPECT_EQ(x.acquire().stamp(), 3u);
}

}  // namespace
}  // namespace ramo::collision
