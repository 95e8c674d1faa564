// Hull placement and the distance Jacobian rows against finite differences.
#include <gtest/gtest.h>

#include <random>

#include "../../support/chains.hpp"
#include "ramo/core/collision/cloud_index.hpp"
#include "ramo/core/collision/convex.hpp"
#include "ramo/core/collision/hull.hpp"

namespace ramo::collision {
namespace {

TEST(SphereHull, PlacesSpheresAtAFrame) {
  SphereHull<4> hull;
  hull.count = 2;
  hull.spheres[0] = {Vec3(0, 0, 0.1), 0.05};
  hull.spheres[1] = {Vec3(0.02, 0, 0.2), 0.03};
  Pose f;
  f.R = so3::rotZ(0.5) * so3::rotX(0.3);
  f.p = Vec3(0.4, -0.1, 0.7);
  std::array<WorldSphere, 4> w{};
  w[3].radius = 9.0;
  placeHull(hull, f, w);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_LT((w[i].centre - (f.R * hull.spheres[i].centre + f.p)).norm(), 1e-15);
    EXPECT_EQ(w[i].radius, hull.spheres[i].radius);
  }
  EXPECT_EQ(w[3].radius, 9.0);  // beyond count: untouched
}

// d(q) of a tool-hull sphere to a box, through the chain: row = grad^T J_point(q).
TEST(SphereHull, ToolHullJointRowMatchesFiniteDifferences) {
  Chain<7> chain;
  ASSERT_EQ(buildChain(test::mixedSevenDescription(), chain), ChainStatus::kOk);
  ChainData<7> data;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const HullSphere hs{Vec3(0.01, 0.02, 0.05), 0.04};
  int checked = 0;
  for (int trial = 0; trial < 30; ++trial) {
    Chain<7>::VecJ q;
    for (int i = 0; i < 7; ++i) q[i] = u(rng);
    forwardKinematics(chain, data, q);
    const Vec3 c = data.tool * hs.centre;
    // A box placed near the sphere so it is inside the influence distance.
    Pose bp;
    bp.R = so3::rotY(0.4 * u(rng));
    bp.p = c + Vec3(0.15 + 0.02 * u(rng), 0.05 * u(rng), 0.03 * u(rng));
    const ConvexObstacle box = makeBoxObstacle(Vec3(0.05, 0.1, 0.08), bp);
    auto dist = [&](const Chain<7>::VecJ& qq) {
      ChainData<7> dd;
      forwardKinematics(chain, dd, qq);
      Proximity p;
      EXPECT_TRUE(distance(WorldSphere{dd.tool * hs.centre, hs.radius}, box, 0.5, p));
      return p.distance;
    };
    Proximity pr;
    ASSERT_TRUE(distance(WorldSphere{c, hs.radius}, box, 0.5, pr));
    Eigen::Matrix<double, 1, 7> row;
    distanceRowJoints(data, chain, 7, c, pr.gradient, row);
    const double h = 1e-6;
    for (int j = 0; j < 7; ++j) {
      Chain<7>::VecJ qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      EXPECT_NEAR((dist(qp) - dist(qm)) / (2 * h), row[j], 1e-6) << "trial " << trial << " joint " << j;
    }
    ++checked;
  }
  EXPECT_EQ(checked, 30);
}

// A trajectory-hull sphere whose centre c(x) depends on variables x through a known map.
TEST(SphereHull, TrajectoryRowMatchesFiniteDifferences) {
  // c(x) = [sin x0 + x1 x2, x0^2 - x2, cos x1 + 0.1 x0] (stand-in for f_p(s, chi_traj)).
  auto centre = [](const Eigen::Vector3d& x) {
    return Vec3(std::sin(x[0]) + x[1] * x[2], x[0] * x[0] - x[2], std::cos(x[1]) + 0.1 * x[0]);
  };
  auto jac = [](const Eigen::Vector3d& x) {
    Eigen::Matrix3d J;
    J << std::cos(x[0]), x[2], x[1], 2 * x[0], 0, -1, 0.1, -std::sin(x[1]), 0;
    return J;
  };
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  auto idx = std::make_unique<CloudIndex<1024>>();
  std::vector<Vec3> pts(500);
  for (auto& p : pts) p = Vec3(u(rng), u(rng), u(rng)) * 3.0;
  ASSERT_EQ(idx->build(pts.data(), 500), CloudBuildStatus::kOk);
  const ConvexObstacle cyl = makeCylinderObstacle(0.1, 0.2, Pose{so3::rotX(0.7), Vec3(0.3, 0.2, 1.2)});
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d x(u(rng), u(rng), u(rng));
    const Eigen::Matrix3d J = jac(x);
    Proximity pc, po;
    ASSERT_TRUE(idx->query(WorldSphere{centre(x), 0.02}, 10.0, pc));
    ASSERT_TRUE(distance(WorldSphere{centre(x), 0.02}, cyl, 10.0, po));
    Eigen::Matrix<double, 1, 3> row_c, row_o;
    distanceRow<3>(pc.gradient, J, row_c);
    distanceRow<3>(po.gradient, J, row_o);
    const double h = 1e-6;
    for (int k = 0; k < 3; ++k) {
      Eigen::Vector3d xp = x, xm = x;
      xp[k] += h;
      xm[k] -= h;
      Proximity a, b, c2, d2;
      ASSERT_TRUE(idx->query(WorldSphere{centre(xp), 0.02}, 10.0, a));
      ASSERT_TRUE(idx->query(WorldSphere{centre(xm), 0.02}, 10.0, b));
      if (a.point == pc.point && b.point == pc.point) {
        EXPECT_NEAR((a.distance - b.distance) / (2 * h), row_c[k], 1e-6);
      }
      ASSERT_TRUE(distance(WorldSphere{centre(xp), 0.02}, cyl, 10.0, c2));
      ASSERT_TRUE(distance(WorldSphere{centre(xm), 0.02}, cyl, 10.0, d2));
      EXPECT_NEAR((c2.distance - d2.distance) / (2 * h), row_o[k], 1e-5);
    }
  }
}

TEST(SphereHull, CentreJacobianOfARotatingFrame) {
  // Frame f(x): R = rotZ(x0) rotX(x1), p = (x0 x2, sin x1, x2^2); angular Jacobian
  // columns: z for x0, rotZ(x0) x for x1, 0 for x2.
  auto frame = [](const Eigen::Vector3d& x) {
    return Pose{so3::rotZ(x[0]) * so3::rotX(x[1]), Vec3(x[0] * x[2], std::sin(x[1]), x[2] * x[2])};
  };
  const Vec3 offset(0.05, -0.02, 0.1);
  const Eigen::Vector3d x(0.3, -0.4, 0.7);
  Eigen::Matrix3d dp, dw, dc;
  dp << x[2], 0, x[0], 0, std::cos(x[1]), 0, 0, 0, 2 * x[2];
  dw.col(0) = Vec3::UnitZ();
  dw.col(1) = so3::rotZ(x[0]) * Vec3::UnitX();
  dw.col(2).setZero();
  sphereCentreJacobian<3>(frame(x), offset, dp, dw, dc);
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d xp = x, xm = x;
    xp[k] += h;
    xm[k] -= h;
    const Vec3 fd = (frame(xp) * offset - frame(xm) * offset) / (2 * h);
    EXPECT_LT((fd - dc.col(k)).norm(), 1e-8) << "column " << k;
  }
}

TEST(SphereHull, DistanceRateOfAMovingObstacle) {
  Pose p0{so3::rotX(0.2), Vec3(0.3, 0.1, 0.0)};
  const Vec3 v(0.1, -0.2, 0.05), w(0.3, 0.1, -0.4);
  const WorldSphere s{Vec3(0.0, 0.0, 0.2), 0.03};
  ConvexObstacle box = makeBoxObstacle(Vec3(0.1, 0.05, 0.08), p0);
  Proximity pr;
  ASSERT_TRUE(distance(s, box, 1.0, pr));
  const double rate = distanceRateFromObstacleMotion(pr.gradient, pr.point, p0.p, v, w);
  const double h = 1e-6;
  auto at = [&](double t) {
    ConvexObstacle b = box;
    b.pose.R = so3::exp(w * t) * p0.R;
    b.pose.p = p0.p + v * t;
    Proximity q;
    EXPECT_TRUE(distance(s, b, 1.0, q));
    return q.distance;
  };
  EXPECT_NEAR((at(h) - at(-h)) / (2 * h), rate, 1e-6);
}

}  // namespace
}  // namespace ramo::collision
