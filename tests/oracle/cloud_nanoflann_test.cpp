// CloudIndex gives the same nearest points as nanoflann on seeded random and structured clouds.
#include <gtest/gtest.h>

#include <random>

#include "../support/nanoflann_cloud.hpp"
#include "ramo/core/collision/cloud_index.hpp"

namespace ramo {
namespace {

using Index = collision::CloudIndex<131072>;

void compare(const std::vector<Vec3>& pts, std::mt19937_64& rng, double lo, double hi, double max_dist, int queries) {
  auto idx = std::make_unique<Index>();
  ASSERT_EQ(idx->build(pts.data(), static_cast<int>(pts.size())), collision::CloudBuildStatus::kOk);
  test::NanoflannCloud cloud{&pts};
  test::NanoflannTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  std::uniform_real_distribution<double> u(lo, hi);
  int found = 0;
  for (int k = 0; k < queries; ++k) {
    const Vec3 c(u(rng), u(rng), u(rng));
    std::size_t i = 0;
    double dn = 0, dr = 0;
    Vec3 p;
    const bool fn = test::nanoflannNearest(tree, c, max_dist, i, dn);
    const bool fr = idx->nearest(c, max_dist, p, dr);
    ASSERT_EQ(fn, fr) << "query " << k;
    if (!fn) continue;
    ++found;
    EXPECT_NEAR(dn, dr, 1e-15) << "query " << k;  // bitwise equal unless FMA contraction (-march) differs
    EXPECT_EQ(pts[i], p) << "query " << k;
  }
  EXPECT_GT(found, queries / 10);
}

TEST(OracleCloudNanoflann, UniformCubeUnboundedAndWithinInfluence) {
  std::mt19937_64 rng(2024);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<Vec3> pts(100000);
  for (auto& p : pts) p = Vec3(u(rng), u(rng), u(rng));
  compare(pts, rng, -0.7, 0.7, 1e9, 2000);
  compare(pts, rng, -0.7, 0.7, 0.02, 2000);
}

TEST(OracleCloudNanoflann, SurfaceCloudLikeABin) {
  // Points on the floor and walls of a box (a depth image of a bin): strongly non-uniform.
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> pts;
  for (int i = 0; i < 50000; ++i) {
    const double a = u(rng), b = u(rng);
    switch (i % 5) {
      case 0: pts.emplace_back(-0.2 + 0.4 * a, -0.15 + 0.3 * b, 0.0); break;
      case 1: pts.emplace_back(-0.2, -0.15 + 0.3 * a, 0.35 * b); break;
      case 2: pts.emplace_back(0.2, -0.15 + 0.3 * a, 0.35 * b); break;
      case 3: pts.emplace_back(-0.2 + 0.4 * a, -0.15, 0.35 * b); break;
      default: pts.emplace_back(-0.2 + 0.4 * a, 0.15, 0.35 * b); break;
    }
  }
  compare(pts, rng, -0.3, 0.4, 0.1, 3000);
  compare(pts, rng, -0.3, 0.4, 1e9, 1000);
}

}  // namespace
}  // namespace ramo
