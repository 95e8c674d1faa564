// Property tests of the allowable manifold (eq. 7-10): for seeded random chi_am inside the
// bounds the goal lies on the surface (plus the tool translations), the tool z axis is the
// inward surface normal turned by the tool rotations, and every Jacobian matches central
// finite differences.
#include <gtest/gtest.h>

#include "../support/manifolds.hpp"

namespace ramo {
namespace {

using manifold::AnySurface;
using manifold::GoalPose;
using manifold::ManifoldStatus;
using manifold::ToolDofKind;
using manifold::TranslationFrame;

/// Independent implicit description of each shipped surface: residual of the point
/// (0 on the surface) and the outward unit normal, from the geometry, not from g_u x g_v.
struct Oracle {
  double residual;
  Vec3 outward;
};

Oracle oracle(const AnySurface& s, const Vec3& x) {
  using namespace manifold;
  if (const auto* p = s.get<PlanePatch>()) {
    const Vec3 d = x - p->center;
    const double out = std::max(std::abs(d.x()) - 0.5 * p->size_x, std::abs(d.y()) - 0.5 * p->size_y);
    return {std::abs(d.z()) + std::max(out, 0.0), Vec3::UnitZ()};
  }
  if (const auto* p = s.get<Disk>()) {
    const double r = std::hypot(x.x(), x.y());
    return {std::abs(x.z() - p->height) + std::max(r - p->radius, 0.0), Vec3::UnitZ()};
  }
  if (const auto* p = s.get<CylinderSide>()) {
    const double r = std::hypot(x.x(), x.y());
    const double out = std::max(-x.z(), x.z() - p->height);
    return {std::abs(r - p->radius) + std::max(out, 0.0), Vec3(x.x(), x.y(), 0.0) / r};
  }
  if (const auto* p = s.get<Sphere>()) return {std::abs(x.norm() - p->radius), x.normalized()};
  const auto* b = s.get<BoxFace>();
  const BoxFace::Axes a = b->axes();
  Vec3 n = Vec3::Zero();
  n[a.normal] = a.sign;
  const double out = std::max(std::abs(x[a.t1]) - 0.5 * b->size[a.t1], std::abs(x[a.t2]) - 0.5 * b->size[a.t2]);
  return {std::abs(x[a.normal] - a.sign * 0.5 * b->size[a.normal]) + std::max(out, 0.0), n};
}

/// R0 whose z axis is the inward normal at a random point turned by up to ~40 deg, so the
/// tool faces the surface as at the start of a real approach.
template <int T>
Mat3 facingReference(const manifold::AllowableManifold<T>& m, std::mt19937_64& rng) {
  const auto chi = test::randomChi(m, rng);
  const Vec3 z = -oracle(m.surface, m.surface.evaluate(chi[0], chi[1]).g).outward;
  std::uniform_real_distribution<double> d(-0.4, 0.4);
  const Mat3 tilt = so3::exp(Vec3(d(rng), d(rng), d(rng)));
  Mat3 R = test::randomRotation(rng);
  // Rotate R so that its z axis becomes tilt * z.
  const Vec3 target = tilt * z;
  const Vec3 k = R.col(2).cross(target);
  const double c = R.col(2).dot(target);
  const Mat3 K = so3::hat(k);
  const Mat3 Rmin = Mat3::Identity() + K + K * K / (1.0 + c);
  return so3::orthonormalize(Rmin * R);
}

template <int T>
void checkProperties(const manifold::ToolDofSet<T>& tool, TranslationFrame tf, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  int ok = 0, checked = 0;
  for (int si = 0; si < test::kShippedSurfaceCount; ++si) {
    auto m = test::makeManifold<T>(test::shippedSurface(si), tool, tf);
    for (int trial = 0; trial < 40; ++trial) {
      m.reference_obj = facingReference(m, rng);
      const Pose obj = test::randomPose(rng);
      const auto chi = test::randomChi(m, rng);
      ASSERT_TRUE(manifold::insideBounds(m, chi, 1e-12));
      GoalPose<T> gp;
      const ManifoldStatus st = manifold::goalPose(m, obj, chi, gp);
      ++checked;
      if (st != ManifoldStatus::kOk) continue;
      ++ok;
      SCOPED_TRACE(testing::Message() << m.surface.name() << " trial " << trial);

      // Independent reconstruction of the tool rotation product and translation.
      Mat3 rot = Mat3::Identity();
      Vec3 phi = Vec3::Zero();
      for (int i = 0; i < T; ++i) {
        if (tool[i].kind == ToolDofKind::kRotation) {
          rot = rot * so3::axisAngle(Vec3::Unit(tool[i].axis), chi[2 + i]);
        } else {
          phi[tool[i].axis] += chi[2 + i];
        }
      }
      const Mat3 A = gp.R * rot.transpose();  // R_obj R_perp
      EXPECT_LT((A.transpose() * A - Mat3::Identity()).norm(), 1e-12);
      EXPECT_NEAR(A.determinant(), 1.0, 1e-12);
      const Vec3 offset = (tf == TranslationFrame::kGoal ? gp.R : A) * phi;
      const Vec3 on_surface = obj.R.transpose() * (gp.p - offset - obj.p);
      const Oracle o = oracle(m.surface, on_surface);
      EXPECT_LT(o.residual, 1e-12) << on_surface.transpose();
      // Tool z axis (before the tool rotations) = inward normal; x perpendicular.
      EXPECT_LT((A.col(2) + obj.R * o.outward).norm(), 1e-12);
      // And the goal frame's z is that axis turned by the tool rotations.
      EXPECT_LT((gp.R.col(2) - A * rot.col(2)).norm(), 1e-12);

      // Jacobians w.r.t. chi_am, central differences.
      const double h = 1e-6;
      for (int i = 0; i < 2 + T; ++i) {
        auto cp = chi, cm = chi;
        cp[i] += h;
        cm[i] -= h;
        GoalPose<T> gpp, gpm;
        (void)manifold::goalPose(m, obj, cp, gpp);
        (void)manifold::goalPose(m, obj, cm, gpm);
        const Vec3 dp = (gpp.p - gpm.p) / (2 * h);
        const Vec3 dw = test::rotationDelta(gpp.R, gpm.R) / (2 * h);
        EXPECT_LT((dp - gp.dp_dchi.col(i)).norm(), 1e-6 * (1.0 + dp.norm())) << "position, chi " << i;
        EXPECT_LT((dw - gp.dw_dchi.col(i)).norm(), 1e-6 * (1.0 + dw.norm())) << "orientation, chi " << i;
      }
      // Jacobians w.r.t. the object twist [v; omega].
      for (int k = 0; k < 6; ++k) {
        Pose op = obj, om = obj;
        if (k < 3) {
          op.p[k] += h;
          om.p[k] -= h;
        } else {
          op.R = so3::exp(h * Vec3::Unit(k - 3)) * obj.R;
          om.R = so3::exp(-h * Vec3::Unit(k - 3)) * obj.R;
        }
        GoalPose<T> gpp, gpm;
        (void)manifold::goalPose(m, op, chi, gpp);
        (void)manifold::goalPose(m, om, chi, gpm);
        const Vec3 dp = (gpp.p - gpm.p) / (2 * h);
        const Vec3 dw = test::rotationDelta(gpp.R, gpm.R) / (2 * h);
        EXPECT_LT((dp - gp.dp_dobject.col(k)).norm(), 1e-6) << "object twist " << k;
        EXPECT_LT((dw - gp.dw_dobject.col(k)).norm(), 1e-6) << "object twist " << k;
      }
    }
  }
  // Facing references never hit a fallback.
  EXPECT_EQ(ok, checked);
  EXPECT_EQ(checked, 40 * test::kShippedSurfaceCount);
}

TEST(ManifoldProperty, GripperGoalFrameTranslations) {
  checkProperties<3>(manifold::gripperToolDofs(), TranslationFrame::kGoal, 11);
}
TEST(ManifoldProperty, GripperNormalFrameTranslations) {
  checkProperties<3>(manifold::gripperToolDofs(), TranslationFrame::kNormal, 12);
}
TEST(ManifoldProperty, Suction) { checkProperties<1>(manifold::suctionToolDofs(), TranslationFrame::kGoal, 13); }
TEST(ManifoldProperty, MixedOrderSixDof) {
  using manifold::ToolDof;
  const manifold::ToolDofSet<6> tool{{ToolDof{ToolDofKind::kRotation, 2}, ToolDof{ToolDofKind::kTranslation, 1},
                                      ToolDof{ToolDofKind::kRotation, 0}, ToolDof{ToolDofKind::kTranslation, 2},
                                      ToolDof{ToolDofKind::kRotation, 1}, ToolDof{ToolDofKind::kTranslation, 0}}};
  checkProperties<6>(tool, TranslationFrame::kGoal, 14);
}
TEST(ManifoldProperty, NoToolDofs) { checkProperties<0>(manifold::ToolDofSet<0>{}, TranslationFrame::kGoal, 15); }

TEST(ManifoldProperty, RotationOrderMatters) {
  // eq. (10) composes in list order: [theta_x, theta_z] != [theta_z, theta_x].
  using manifold::ToolDof;
  auto a = test::makeManifold<2>(manifold::Disk{0.05, 0.0},
                                 {{ToolDof{ToolDofKind::kRotation, 0}, ToolDof{ToolDofKind::kRotation, 2}}});
  auto b = test::makeManifold<2>(manifold::Disk{0.05, 0.0},
                                 {{ToolDof{ToolDofKind::kRotation, 2}, ToolDof{ToolDofKind::kRotation, 0}}});
  Eigen::Vector4d ca(0.01, 0.02, 0.5, 0.7), cb(0.01, 0.02, 0.7, 0.5);
  GoalPose<2> ga, gb;
  ASSERT_EQ(manifold::goalPose(a, Pose{}, ca, ga), ManifoldStatus::kOk);
  ASSERT_EQ(manifold::goalPose(b, Pose{}, cb, gb), ManifoldStatus::kOk);
  EXPECT_GT((ga.R - gb.R).norm(), 0.1);
  // Intrinsic order: R_G = R_perp Rx(0.5) Rz(0.7).
  EXPECT_LT((ga.R - ga.normal.R * so3::rotX(0.5) * so3::rotZ(0.7)).norm(), 1e-12);
}

}  // namespace
}  // namespace ramo
