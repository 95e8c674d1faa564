// Convex obstacles against closed forms (sphere, box, capsule, cylinder, cube as a point
// set): distances within 1e-6 m, gradients against finite differences, intersection tests.
#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "ramo/core/collision/convex.hpp"

namespace ramo::collision {
namespace {

Pose randomPose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vec3 axis(u(rng), u(rng), u(rng));
  axis.normalize();
  return Pose{so3::axisAngle(axis, 3.0 * u(rng)), Vec3(u(rng), u(rng), u(rng))};
}

double segmentDistance(const Vec3& q, double h) {  // segment from (0,0,-h) to (0,0,h)
  const double z = std::clamp(q.z(), -h, h);
  return (q - Vec3(0, 0, z)).norm();
}

/// Signed distance of the point c to the obstacle surface (closed forms; tests only).
double closedForm(const ConvexObstacle& o, const Vec3& c) {
  const Vec3 q = o.pose.R.transpose() * (c - o.pose.p);
  switch (o.shape) {
    case ConvexShape::kSphere: return q.norm() - o.radius;
    case ConvexShape::kCapsule: return segmentDistance(q, o.half_length) - o.radius;
    case ConvexShape::kBox: {
      const Vec3 e = q.cwiseAbs() - o.half_extents;
      return e.cwiseMax(0.0).norm() + std::min(e.maxCoeff(), 0.0);
    }
    case ConvexShape::kCylinder: {
      const double dr = std::hypot(q.x(), q.y()) - o.radius, dz = std::abs(q.z()) - o.half_length;
      return std::hypot(std::max(dr, 0.0), std::max(dz, 0.0)) + std::min(std::max(dr, dz), 0.0);
    }
    case ConvexShape::kPointSet: break;
  }
  return 0.0;
}

ConvexObstacle cubeAsPointSet(const Vec3& h, const Pose& pose) {
  std::array<Vec3, 8> v;
  for (int i = 0; i < 8; ++i)
    v[static_cast<std::size_t>(i)] = Vec3((i & 1) ? h.x() : -h.x(), (i & 2) ? h.y() : -h.y(), (i & 4) ? h.z() : -h.z());
  ConvexObstacle o;
  EXPECT_TRUE(makePointSetObstacle(v.data(), 8, pose, o));
  return o;
}

struct Case {
  ConvexObstacle obstacle;
  std::function<double(const Vec3&)> truth;
  bool exact_inside;  // the core has no interior (point, segment): GJK exact everywhere
};

std::vector<Case> cases(std::mt19937_64& rng) {
  std::vector<Case> out;
  for (int i = 0; i < 6; ++i) {
    const Pose p = randomPose(rng);
    const ConvexObstacle s = makeSphereObstacle(0.12, p);
    out.push_back({s, [s](const Vec3& c) { return closedForm(s, c); }, true});
    const ConvexObstacle b = makeBoxObstacle(Vec3(0.2, 0.1, 0.05), p);
    out.push_back({b, [b](const Vec3& c) { return closedForm(b, c); }, false});
    const ConvexObstacle k = makeCapsuleObstacle(0.05, 0.15, p);
    out.push_back({k, [k](const Vec3& c) { return closedForm(k, c); }, true});
    const ConvexObstacle y = makeCylinderObstacle(0.08, 0.12, p);
    out.push_back({y, [y](const Vec3& c) { return closedForm(y, c); }, false});
    const ConvexObstacle b2 = makeBoxObstacle(Vec3(0.1, 0.15, 0.2), p);
    const ConvexObstacle ps = cubeAsPointSet(Vec3(0.1, 0.15, 0.2), p);
    out.push_back({ps, [b2](const Vec3& c) { return closedForm(b2, c); }, false});
  }
  return out;
}

TEST(ConvexDistance, MatchesClosedFormsWithin1um) {
  std::mt19937_64 rng(1234);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double infl = 0.2;
  int found = 0, outside = 0;
  for (const Case& k : cases(rng)) {
    for (int t = 0; t < 400; ++t) {
      const double r = 0.01 + 0.04 * (u(rng) + 1.0);
      const Vec3 c = k.obstacle.pose.p + 0.45 * Vec3(u(rng), u(rng), u(rng));
      const double truth = k.truth(c) - r;
      Proximity pr;
      const bool f = distance(WorldSphere{c, r}, k.obstacle, infl, pr);
      const bool centre_inside = k.truth(c) + margin(k.obstacle) <= 0.0;
      if (std::abs(truth - infl) > 1e-6) { EXPECT_EQ(f, truth < infl) << toString(k.obstacle.shape) << " d=" << truth; }
      if (!f) continue;
      ++found;
      if (centre_inside && !k.exact_inside) {
        // Centre inside a solid core: libccd MPR penetration, a penetration is reported.
        EXPECT_LT(pr.distance, -r + 1e-9);
        continue;
      }
      ++outside;
      EXPECT_NEAR(pr.distance, truth, 1e-6) << toString(k.obstacle.shape) << " t=" << t;
      EXPECT_NEAR(pr.gradient.norm(), 1.0, 1e-12);
      EXPECT_NEAR(k.truth(pr.point), 0.0, 1e-6) << "closest point on the surface";
      EXPECT_NEAR((c - pr.point).norm() - r, std::abs(pr.distance + r) - r, 1e-6);
      // Gradient against central differences of the closed form.
      const double h = 1e-6;
      for (int i = 0; i < 3; ++i) {
        Vec3 cp = c, cm = c;
        cp[i] += h;
        cm[i] -= h;
        EXPECT_NEAR((k.truth(cp) - k.truth(cm)) / (2 * h), pr.gradient[i], 2e-4) << toString(k.obstacle.shape);
      }
    }
  }
  EXPECT_GT(found, 3000);
  EXPECT_GT(outside, 2500);
}

TEST(ConvexDistance, SphereSphereCapsuleExactAlsoWhenTheCentreIsInside) {
  const ConvexObstacle s = makeSphereObstacle(0.2, Pose{Mat3::Identity(), Vec3(1, 0, 0)});
  Proximity pr;
  ASSERT_TRUE(distance(WorldSphere{Vec3(0.95, 0, 0), 0.05}, s, 0.1, pr));
  EXPECT_NEAR(pr.distance, 0.05 - 0.2 - 0.05, 1e-12);
  EXPECT_NEAR((pr.gradient - Vec3(-1, 0, 0)).norm(), 0.0, 1e-12);
  const ConvexObstacle c = makeCapsuleObstacle(0.1, 0.3, Pose{});
  ASSERT_TRUE(distance(WorldSphere{Vec3(0.02, 0, 0.35), 0.01}, c, 0.1, pr));
  EXPECT_NEAR(pr.distance, std::hypot(0.02, 0.05) - 0.1 - 0.01, 1e-12);
}

TEST(ConvexDistance, BoxInsideUsesLibccdPenetration) {
  const ConvexObstacle b = makeBoxObstacle(Vec3(0.3, 0.2, 0.1), Pose{});
  Proximity pr;
  ASSERT_TRUE(distance(WorldSphere{Vec3(0.0, 0.0, 0.06), 0.02}, b, 0.1, pr));
  EXPECT_NEAR(pr.distance, -0.04 - 0.02, 1e-6);  // ray from the centre hits the nearest face
  EXPECT_NEAR((pr.gradient - Vec3::UnitZ()).norm(), 0.0, 1e-6);
}

TEST(ConvexDistance, FarAndMovingObstacles) {
  ConvexObstacle b = makeBoxObstacle(Vec3(0.1, 0.1, 0.1), Pose{});
  const WorldSphere s{Vec3(0.5, 0, 0), 0.05};
  Proximity pr;
  EXPECT_FALSE(distance(s, b, 0.2, pr));
  b.pose.p = Vec3(0.2, 0, 0);  // the obstacle moved this cycle
  ASSERT_TRUE(distance(s, b, 0.2, pr));
  EXPECT_NEAR(pr.distance, 0.5 - 0.3 - 0.05, 1e-9);
}

TEST(ConvexIntersects, AgreesWithClosedFormsAwayFromContact) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0, misses = 0;
  for (const Case& k : cases(rng)) {
    for (int t = 0; t < 200; ++t) {
      const double r = 0.03;
      const Vec3 c = k.obstacle.pose.p + 0.4 * Vec3(u(rng), u(rng), u(rng));
      const double d = k.truth(c) - r;
      if (std::abs(d) < 1e-4) continue;
      EXPECT_EQ(intersects(WorldSphere{c, r}, k.obstacle), d < 0.0) << toString(k.obstacle.shape) << " d=" << d;
      (d < 0.0 ? hits : misses)++;
    }
  }
  EXPECT_GT(hits, 200);
  EXPECT_GT(misses, 200);
}

// The libccd-only variant: exact where the centre-to-centre ray meets the closest feature.
TEST(ConvexDistanceMpr, ExactForSpheresAndFacesApproximateAtEdges) {
  const ConvexObstacle s = makeSphereObstacle(0.1, Pose{so3::rotZ(0.3), Vec3(0.2, 0.1, 0)});
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int t = 0; t < 200; ++t) {
    const Vec3 c = s.pose.p + 0.3 * Vec3(u(rng), u(rng), u(rng));
    const double truth = closedForm(s, c) - 0.02;
    Proximity pr;
    if (distanceMpr(WorldSphere{c, 0.02}, s, 0.2, pr)) { EXPECT_NEAR(pr.distance, truth, 1e-6); }
  }
  const ConvexObstacle b = makeBoxObstacle(Vec3(0.2, 0.2, 0.05), Pose{});
  Proximity pr;
  ASSERT_TRUE(distanceMpr(WorldSphere{Vec3(0.05, -0.03, 0.15), 0.02}, b, 0.2, pr));  // above the top face
  EXPECT_NEAR(pr.distance, 0.1 - 0.02, 1e-6);
  double worst = 0.0;
  for (int t = 0; t < 300; ++t) {
    const Vec3 c(0.2 + 0.1 * (u(rng) + 1.0), 0.2 + 0.1 * (u(rng) + 1.0), 0.05 + 0.05 * u(rng));  // edge/corner region
    Proximity p;
    if (distanceMpr(WorldSphere{c, 0.02}, b, 0.25, p)) worst = std::max(worst, std::abs(p.distance - (closedForm(b, c) - 0.02)));
  }
  RecordProperty("mpr_edge_worst_error_m", std::to_string(worst));
  std::printf("libccd MPR inflated-sphere distance, worst error near box edges/corners: %.3g m\n", worst);
  EXPECT_GT(worst, 1e-6);  // documents why distance() does not use MPR for the separation
}

TEST(ConvexPointSet, HoldsUpToItsCapacityAndSupportsOnlyItsOwnPoints) {
  std::array<Vec3, ConvexObstacle::kMaxPoints + 1> v;
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = Vec3(static_cast<double>(i), 0.0, 0.0);
  ConvexObstacle o;
  EXPECT_FALSE(makePointSetObstacle(v.data(), static_cast<int>(v.size()), Pose{}, o));
  EXPECT_FALSE(makePointSetObstacle(v.data(), 0, Pose{}, o));
  ASSERT_TRUE(makePointSetObstacle(v.data(), static_cast<int>(ConvexObstacle::kMaxPoints), Pose{}, o));
  EXPECT_EQ(o.points.size(), ConvexObstacle::kMaxPoints);
  EXPECT_EQ(coreSupport(o, Vec3::UnitX()), v[ConvexObstacle::kMaxPoints - 1]);
  // Rebuilt from two points: the 64 earlier ones are gone, the support is one of the two.
  const std::array<Vec3, 2> two{Vec3(0.5, 0.0, 0.0), Vec3(-0.5, 0.0, 0.0)};
  ASSERT_TRUE(makePointSetObstacle(two.data(), 2, Pose{}, o));
  EXPECT_EQ(o.points.size(), 2u);
  EXPECT_EQ(coreSupport(o, Vec3::UnitX()), two[0]);
  EXPECT_EQ(coreSupport(o, -Vec3::UnitX()), two[1]);
  EXPECT_EQ(o.centre_local, Vec3::Zero());
}

}  // namespace
}  // namespace ramo::collision
