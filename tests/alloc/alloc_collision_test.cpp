// Cloud queries, convex distances and intersection tests, hull placement, Jacobian rows,
// the index build and the hand-off allocate nothing (after construction).
#include <ccd/ccd.h>
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "../support/chains.hpp"
#include "alloc_guard.hpp"
#include "ramo/core/collision/cloud_index.hpp"
#include "ramo/core/collision/convex.hpp"
#include "ramo/core/collision/hull.hpp"

namespace ramo::collision {
namespace {

TEST(AllocCollision, QueriesBuildAndHandOffAllocateNothing) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<Vec3> pts(50000);
  for (auto& p : pts) p = Vec3(u(rng), u(rng), u(rng));
  CloudIndexExchange<65536> x;
  std::array<WorldSphere, 20> spheres;
  for (auto& s : spheres) s = WorldSphere{Vec3(u(rng), u(rng), u(rng)), 0.03};
  std::array<Proximity, 20> out;
  std::array<ConvexObstacle, 5> obstacles{
      makeSphereObstacle(0.1, Pose{}), makeBoxObstacle(Vec3(0.1, 0.2, 0.3), Pose{so3::rotX(0.3), Vec3(0.1, 0, 0)}),
      makeCapsuleObstacle(0.05, 0.2, Pose{}), makeCylinderObstacle(0.1, 0.1, Pose{so3::rotY(0.2), Vec3(0, 0.1, 0)}), {}};
  const std::array<Vec3, 4> tet{Vec3(0, 0, 0), Vec3(0.2, 0, 0), Vec3(0, 0.2, 0), Vec3(0, 0, 0.2)};
  ASSERT_TRUE(makePointSetObstacle(tet.data(), 4, Pose{}, obstacles[4]));
  SphereHull<4> hull;
  hull.count = 2;
  hull.spheres[0] = {Vec3(0, 0, 0.05), 0.04};
  hull.spheres[1] = {Vec3(0, 0, 0.12), 0.03};
  std::array<WorldSphere, 4> placed{};
  Chain<7> chain;
  ASSERT_EQ(buildChain(test::mixedSevenDescription(), chain), ChainStatus::kOk);
  ChainData<7> data;
  forwardKinematics(chain, data, Chain<7>::VecJ::Constant(0.2));
  Eigen::Matrix<double, 1, 7> row;
  Eigen::Matrix<double, 3, 5> dc = Eigen::Matrix<double, 3, 5>::Ones();
  Eigen::Matrix<double, 1, 5> row5;
  double acc = 0.0;
  int found = 0;

  test::AllocGuard g;
  ASSERT_EQ(x.back().build(pts.data(), 50000), CloudBuildStatus::kOk);  // builder side
  x.publish();
  for (int cycle = 0; cycle < 50; ++cycle) {
    const auto& idx = x.acquire();  // control side
    found += idx.queryBatch(spheres.data(), 20, 0.1, out.data());
    placeHull(hull, data.tool, placed);
    for (const auto& o : obstacles) {
      for (int i = 0; i < 2; ++i) {
        Proximity p;
        const WorldSphere s{placed[static_cast<std::size_t>(i)].centre - Vec3(0, 0, 0.3 * cycle / 50.0), 0.03};
        if (distance(s, o, 0.5, p)) {
          distanceRowJoints(data, chain, 7, s.centre, p.gradient, row);
          distanceRow<5>(p.gradient, dc, row5);
          acc += row.sum() + row5.sum() + p.distance;
        }
        Proximity q;
        if (distanceMpr(s, o, 0.5, q)) acc += q.distance;
        acc += intersects(s, o) ? 1.0 : 0.0;
      }
    }
  }
  EXPECT_EQ(g.allocations(), 0);
  EXPECT_GT(found, 0);
  EXPECT_TRUE(std::isfinite(acc));
}

// Why distance() does not use libccd's EPA (ccdGJKPenetration): it allocates its polytope
// on every call. This also shows the guard sees allocations made inside libccd.
void supportBall(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto* c = static_cast<const Vec3*>(obj);
  const Vec3 d(dir->v[0], dir->v[1], dir->v[2]);
  const Vec3 p = *c + 0.1 * d.normalized();
  out->v[0] = p.x();
  out->v[1] = p.y();
  out->v[2] = p.z();
}

TEST(AllocCollision, LibccdEpaAllocatesSoItIsNotUsed) {
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = supportBall;
  ccd.support2 = supportBall;
  const Vec3 a(0, 0, 0), b(0.15, 0.02, 0);
  ccd_real_t depth = 0;
  ccd_vec3_t dir, pos;
  test::AllocGuard g;
  ASSERT_EQ(ccdGJKPenetration(&a, &b, &ccd, &depth, &dir, &pos), 0);
  EXPECT_GT(g.allocations(), 0);
  EXPECT_GT(depth, 0.0);
}

}  // namespace
}  // namespace ramo::collision
