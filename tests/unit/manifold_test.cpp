// Unit tests of the manifold pieces: surface derivatives, the normal frame of eq. (7)-(8)
// including the degenerate case x_0 || z_perp, bound rows, sampling, a user surface.
#include <gtest/gtest.h>

#include <iostream>

#include "../support/manifolds.hpp"

namespace ramo {
namespace {

using namespace manifold;

TEST(Surfaces, DerivativesMatchFiniteDifferences) {
  std::mt19937_64 rng(21);
  const double h = 1e-6;
  for (int si = 0; si < test::kShippedSurfaceCount; ++si) {
    const AnySurface s = test::shippedSurface(si);
    const SurfaceDomain d = s.domain();
    std::uniform_real_distribution<double> du(d.u.lower, d.u.upper), dv(d.v.lower, d.v.upper);
    for (int k = 0; k < 50; ++k) {
      const double u = du(rng), v = dv(rng);
      const SurfacePoint p = s.evaluate(u, v);
      const SurfacePoint pu1 = s.evaluate(u + h, v), pu0 = s.evaluate(u - h, v);
      const SurfacePoint pv1 = s.evaluate(u, v + h), pv0 = s.evaluate(u, v - h);
      EXPECT_LT((p.gu - (pu1.g - pu0.g) / (2 * h)).norm(), 1e-8) << s.name();
      EXPECT_LT((p.gv - (pv1.g - pv0.g) / (2 * h)).norm(), 1e-8) << s.name();
      EXPECT_LT((p.guu - (pu1.gu - pu0.gu) / (2 * h)).norm(), 1e-7) << s.name();
      EXPECT_LT((p.guv - (pv1.gu - pv0.gu) / (2 * h)).norm(), 1e-7) << s.name();
      EXPECT_LT((p.guv - (pu1.gv - pu0.gv) / (2 * h)).norm(), 1e-7) << s.name();
      EXPECT_LT((p.gvv - (pv1.gv - pv0.gv) / (2 * h)).norm(), 1e-7) << s.name();
    }
  }
}

TEST(Surfaces, SphereTopIsRegularAndPolesAreOnTheEquator) {
  const Sphere s{0.05};
  const SurfacePoint top = s.evaluate(0.0, 0.0);
  EXPECT_LT((top.g - Vec3(0, 0, 0.05)).norm(), 1e-15);
  EXPECT_NEAR(top.gu.cross(top.gv).norm(), 0.05 * 0.05, 1e-15);  // full rank at the top
  const SurfacePoint pole = s.evaluate(0.3, 0.5 * test::kPi);
  EXPECT_LT((pole.g - Vec3(0.05, 0, 0)).norm(), 1e-15);
  EXPECT_LT(pole.gu.cross(pole.gv).norm(), 1e-15);
  NormalFrame f;
  EXPECT_EQ(normalFrame(pole, Mat3::Identity(), f), ManifoldStatus::kSingularSurface);
  EXPECT_TRUE(f.R.allFinite());
  EXPECT_LT((f.R.transpose() * f.R - Mat3::Identity()).norm(), 1e-12);
  // The natural domain stays clear of the poles.
  EXPECT_LT(s.domain().v.upper, 0.5 * test::kPi);
}

TEST(Surfaces, DiskNonlinearBoundIsEq14) {
  const Disk d{0.1, 0.0};
  NonlinearBounds nb;
  surfaceNonlinearBounds(d, 0.06, -0.07, nb);
  ASSERT_EQ(nb.size(), 1u);
  EXPECT_NEAR(nb[0].value, 0.06 * 0.06 + 0.07 * 0.07 - 0.01, 1e-15);
  EXPECT_NEAR(nb[0].d_u, 0.12, 1e-15);
  EXPECT_NEAR(nb[0].d_v, -0.14, 1e-15);
  surfaceNonlinearBounds(CylinderSide{}, 0.0, 0.0, nb);
  EXPECT_EQ(nb.size(), 0u);
  const AnySurface any = d;
  any.nonlinearBounds(0.06, -0.07, nb);
  EXPECT_EQ(nb.size(), 1u);
}

// --- the normal frame ------------------------------------------------------------------

/// A surface point whose inward normal is n (plane through the origin).
SurfacePoint pointWithNormal(const Vec3& n) {
  // gu x gv = -n with gu, gv orthonormal.
  const Vec3 t = n.unitOrthogonal();
  SurfacePoint p;
  p.gu = t;
  p.gv = -n.cross(t);  // t x (-n x t) = -n (t . t) + t (t . n) = -n
  return p;
}

bool orthonormal(const Mat3& R) {
  return (R.transpose() * R - Mat3::Identity()).norm() < 1e-12 && std::abs(R.determinant() - 1.0) < 1e-12;
}

TEST(NormalFrame, IsEq8NormalisedAwayFromTheDegeneracy) {
  std::mt19937_64 rng(31);
  int checked = 0;
  for (int k = 0; k < 2000; ++k) {
    const Mat3 R0 = test::randomRotation(rng);
    const Vec3 n = test::randomRotation(rng).col(0);
    const Vec3 a = R0.col(0) - R0.col(0).dot(n) * n;
    if (a.norm() < kBlendHigh) continue;
    ++checked;
    NormalFrame f;
    ASSERT_EQ(normalFrame(pointWithNormal(n), R0, f), ManifoldStatus::kOk);
    EXPECT_LT((f.R.col(2) - n).norm(), 1e-12);
    EXPECT_LT((f.R.col(0) - a.normalized()).norm(), 1e-12);  // eq. (8), normalised
    EXPECT_LT((f.R.col(1) - n.cross(a.normalized())).norm(), 1e-12);
    EXPECT_EQ(f.eq8_weight, 1.0);
  }
  EXPECT_GT(checked, 1500);
}

TEST(NormalFrame, ExactlyParallelX0IsHandled) {
  // Plane: inward normal -z_obj. x_0 = -z_obj (and +z_obj), z_0 = x_obj: eq. (8) gives 0.
  for (double sign : {-1.0, 1.0}) {
    Mat3 R0;
    R0.col(0) = Vec3(0, 0, sign);
    R0.col(2) = Vec3(1, 0, 0);
    R0.col(1) = R0.col(2).cross(R0.col(0));
    ASSERT_TRUE(orthonormal(R0));
    NormalFrame f;
    ASSERT_EQ(normalFrame(PlanePatch{}.evaluate(0.01, 0.02), R0, f), ManifoldStatus::kOk);
    EXPECT_TRUE(orthonormal(f.R));
    EXPECT_LT((f.R.col(2) - Vec3(0, 0, -1)).norm(), 1e-15);
    EXPECT_EQ(f.eq8_weight, 0.0);
    // Minimal rotation z_0 = x -> -z is Ry(+90 deg); it carries x_0 = sign*z to sign*x.
    EXPECT_LT((f.R.col(0) - Vec3(sign, 0, 0)).norm(), 1e-12);
  }
}

/// (u, v) of the shipped sphere at the point with inward normal n (object = world).
Eigen::Vector2d sphereParams(const Vec3& n) {
  const Vec3 g = -n;
  return {std::atan2(-g.y(), g.z()), std::asin(std::clamp(g.x(), -1.0, 1.0))};
}

TEST(NormalFrame, SmoothThroughTheBlendBandWhenFacingTheTool) {
  // Sweep the sphere normal through x_0 along two great circles on which z_perp . z_0 >= 0
  // and check status, orthonormality, continuity and the Jacobian against differences.
  std::mt19937_64 rng(41);
  AllowableManifold<0> m;
  m.surface = Sphere{0.05};
  int in_band = 0, pure_fallback = 0;
  double max_gain = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Mat3 R0 = test::randomRotation(rng);
    m.reference_obj = R0;
    for (int circle = 0; circle < 2; ++circle) {
      const Vec3 other = circle == 0 ? R0.col(1) : R0.col(2);
      Mat3 prev = Mat3::Zero();
      Vec3 prev_n = Vec3::Zero();
      for (int i = 0; i <= 400; ++i) {
        const double t = -0.6 + 1.2 * i / 400.0;
        const double tt = circle == 1 ? std::abs(t) : t;  // keep z_perp . z_0 >= 0
        const Vec3 n = std::cos(tt) * R0.col(0) + std::sin(tt) * other;
        if (std::abs(n.x()) > 0.95) continue;  // stay clear of the sphere's poles
        const Eigen::Vector2d uv = sphereParams(n);
        GoalPose<0> gp;
        ASSERT_EQ(goalPose(m, Pose{}, uv, gp), ManifoldStatus::kOk) << t;
        ASSERT_TRUE(orthonormal(gp.R));
        ASSERT_LT((gp.R.col(2) - n).norm(), 1e-9);
        if (gp.normal.eq8_weight < 1.0) ++in_band;
        if (gp.normal.eq8_weight == 0.0) ++pure_fallback;
        if (prev.norm() > 0.0) {
          // Frame rotation per rotation of the normal (rad/rad); continuity with bounded gain.
          const double gain = test::rotationDelta(gp.R, prev).norm() / std::acos(std::min(1.0, n.dot(prev_n)));
          max_gain = std::max(max_gain, gain);
        }
        prev = gp.R;
        prev_n = n;
        const double h = 1e-6;
        for (int j = 0; j < 2; ++j) {
          Eigen::Vector2d p1 = uv, p0 = uv;
          p1[j] += h;
          p0[j] -= h;
          GoalPose<0> g1, g0;
          (void)goalPose(m, Pose{}, p1, g1);
          (void)goalPose(m, Pose{}, p0, g0);
          const Vec3 dw = test::rotationDelta(g1.R, g0.R) / (2 * h);
          EXPECT_LT((dw - gp.dw_dchi.col(j)).norm(), 1e-5 * (1.0 + dw.norm())) << "t = " << t << " chi " << j;
          const Vec3 dz = (g1.normal.R.col(2) - g0.normal.R.col(2)) / (2 * h);
          EXPECT_LT((dz - (j == 0 ? gp.normal.dz_du : gp.normal.dz_dv)).norm(), 1e-6);
        }
      }
    }
  }
  EXPECT_GT(in_band, 500);
  EXPECT_GT(pure_fallback, 0);
  EXPECT_LT(max_gain, 8.0);  // measured 6.2 with the band s in [0, 0.5]
  std::cout << "max frame/normal rotation gain in the blend band: " << max_gain << "\n";
}

TEST(NormalFrame, NeverDegenerateWhenTheSurfaceFacesTheTool) {
  std::mt19937_64 rng(51);
  int in_band = 0;
  for (int k = 0; k < 20000; ++k) {
    const Mat3 R0 = test::randomRotation(rng);
    // Normals concentrated near +-x_0 (the band), with z_perp . z_0 >= 0.
    std::normal_distribution<double> d(0.0, 0.15);
    Vec3 n = (k % 2 ? 1.0 : -1.0) * R0.col(0) + d(rng) * R0.col(1) + std::abs(d(rng)) * R0.col(2);
    n.normalize();
    NormalFrame f;
    ASSERT_EQ(normalFrame(pointWithNormal(n), R0, f), ManifoldStatus::kOk);
    ASSERT_TRUE(orthonormal(f.R));
    if (f.eq8_weight < 1.0) ++in_band;
  }
  EXPECT_GT(in_band, 10000);
}

TEST(NormalFrame, TheUnavoidableZeroFacesAwayFromTheTool) {
  // On the circle n = cos t x_0 - sin t z_0 (z_perp . z_0 < 0) eq. (8) and the fallback are
  // antiparallel, so the blend crosses zero at one s* in the band (hairy-ball theorem).
  // There the frame reports kDegenerateFrame and stays finite and orthonormal.
  const Mat3 R0 = so3::rpy(0.3, -0.2, 1.1);
  auto blend = [](double s) {
    const double t = std::clamp((s - kBlendLow) / (kBlendHigh - kBlendLow), 0.0, 1.0);
    const double w = t * t * (3 - 2 * t);
    return w * s - (1 - w);  // signed length of the blended axis along a/|a|
  };
  double lo = kBlendLow, hi = kBlendHigh;
  ASSERT_LT(blend(lo), 0.0);
  ASSERT_GT(blend(hi), 0.0);
  for (int i = 0; i < 200; ++i) (blend(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
  const double t = std::asin(0.5 * (lo + hi));
  const Vec3 n = std::cos(t) * R0.col(0) - std::sin(t) * R0.col(2);
  NormalFrame f;
  EXPECT_EQ(normalFrame(pointWithNormal(n), R0, f), ManifoldStatus::kDegenerateFrame);
  EXPECT_TRUE(orthonormal(f.R));
  EXPECT_LT((f.R.col(2) - n).norm(), 1e-12);
  // Just outside the zero the frame is regular again.
  const double t2 = std::asin(0.5 * (lo + hi) + 0.01);
  EXPECT_EQ(normalFrame(pointWithNormal(std::cos(t2) * R0.col(0) - std::sin(t2) * R0.col(2)), R0, f),
            ManifoldStatus::kOk);
}

TEST(NormalFrame, NonFiniteInputIsReported) {
  SurfacePoint p = PlanePatch{}.evaluate(0, 0);
  p.gu.x() = std::numeric_limits<double>::quiet_NaN();
  NormalFrame f;
  EXPECT_EQ(normalFrame(p, Mat3::Identity(), f), ManifoldStatus::kNonFinite);
  EXPECT_TRUE(f.R.allFinite());
  AllowableManifold<1> m;
  GoalPose<1> gp;
  EXPECT_EQ(goalPose(m, Pose{}, Eigen::Vector3d(0, std::numeric_limits<double>::infinity(), 0), gp),
            ManifoldStatus::kNonFinite);
  EXPECT_TRUE(gp.p.allFinite());
}

// --- bounds, rows, sampling --------------------------------------------------------------

TEST(ManifoldRows, BoundsNonlinearAndPreferred) {
  auto m = test::makeManifold<3>(Disk{0.05, 0.1}, gripperToolDofs());
  m.bounds.lower[3] = -std::numeric_limits<double>::infinity();  // phi_z unbounded: no row
  m.bounds.upper[3] = std::numeric_limits<double>::infinity();
  m.bounds.has_preferred[4] = true;
  m.bounds.preferred[4] = 0.2;
  const Eigen::Matrix<double, 5, 1> chi(0.01, -0.02, 0.003, 0.0, 0.25);
  ManifoldRows<3> rows;
  manifoldRows(m, chi, rows);
  ASSERT_EQ(rows.count, 4 + 1 + 1);
  int vars[4] = {0, 1, 2, 4};
  for (int i = 0; i < 4; ++i) {
    const auto& r = rows.rows[static_cast<std::size_t>(i)];
    EXPECT_EQ(r.kind, ManifoldRowKind::kBound);
    EXPECT_EQ(r.variable, vars[i]);
    EXPECT_EQ(r.value, chi[vars[i]]);
    EXPECT_EQ(r.gradient.sum(), 1.0);
    EXPECT_EQ(r.gradient[vars[i]], 1.0);
    EXPECT_EQ(r.lower, m.bounds.lower[vars[i]]);
    EXPECT_EQ(r.upper, m.bounds.upper[vars[i]]);
  }
  const auto& nl = rows.rows[4];
  EXPECT_EQ(nl.kind, ManifoldRowKind::kNonlinearBound);
  EXPECT_NEAR(nl.value, 0.01 * 0.01 + 0.02 * 0.02 - 0.05 * 0.05, 1e-15);
  EXPECT_NEAR(nl.gradient[0], 0.02, 1e-15);
  EXPECT_NEAR(nl.gradient[1], -0.04, 1e-15);
  EXPECT_EQ(nl.upper, 0.0);
  const auto& pr = rows.rows[5];
  EXPECT_EQ(pr.kind, ManifoldRowKind::kPreferred);
  EXPECT_EQ(pr.variable, 4);
  EXPECT_NEAR(pr.value, 0.05, 1e-15);
  EXPECT_FALSE(insideBounds(m, Eigen::Matrix<double, 5, 1>(0.04, 0.04, 0, 0, 0)));  // outside the circle
  EXPECT_TRUE(insideBounds(m, Eigen::Matrix<double, 5, 1>(0.03, 0.03, 0, 0, 0)));
}

TEST(Sampling, DeterministicInsideAndSpread) {
  auto m = test::makeManifold<1>(Disk{0.05, 0.0}, suctionToolDofs());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  int accepted = 0;
  for (std::uint64_t i = 0; i < 400; ++i) {
    Eigen::Vector3d a, b;
    const bool ok = sampleChi(m, i, a);
    EXPECT_EQ(ok, sampleChi(m, i, b));
    EXPECT_EQ(a, b);
    if (!ok) continue;
    ++accepted;
    EXPECT_TRUE(insideBounds(m, a));
    lo = lo.cwiseMin(a);
    hi = hi.cwiseMax(a);
  }
  // pi/4 of the box is inside the circle.
  EXPECT_NEAR(accepted / 400.0, test::kPi / 4, 0.05);
  EXPECT_GT(hi[0] - lo[0], 0.09);
  EXPECT_GT(hi[2] - lo[2], 1.5);
}

// --- a surface defined outside the library -----------------------------------------------

/// z = c (u^2 + v^2): a paraboloid cap, written as a user would (no change to the library).
struct Paraboloid {
  double c = 2.0;
  [[nodiscard]] SurfacePoint evaluate(double u, double v) const {
    SurfacePoint p;
    p.g = Vec3(u, v, c * (u * u + v * v));
    p.gu = Vec3(1, 0, 2 * c * u);
    p.gv = Vec3(0, 1, 2 * c * v);
    p.guu = Vec3(0, 0, 2 * c);
    p.gvv = Vec3(0, 0, 2 * c);
    return p;
  }
  [[nodiscard]] SurfaceDomain domain() const { return {{-0.1, 0.1, false}, {-0.1, 0.1, false}}; }
};
static_assert(Surface<Paraboloid>);

TEST(UserSurface, WorksWithTheGenericManifold) {
  AllowableManifold<1, Paraboloid> m;
  m.tool = suctionToolDofs();
  m.reference_obj = so3::rotX(test::kPi);  // tool pointing down onto the cap
  const Pose obj{so3::rpy(0.1, 0.2, 0.3), Vec3(0.5, 0.1, 0.2)};
  const Eigen::Vector3d chi(0.05, -0.03, 0.4);
  GoalPose<1> gp;
  ASSERT_EQ(goalPose(m, obj, chi, gp), ManifoldStatus::kOk);
  const double h = 1e-6;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d cp = chi, cm = chi;
    cp[i] += h;
    cm[i] -= h;
    GoalPose<1> a, b;
    (void)goalPose(m, obj, cp, a);
    (void)goalPose(m, obj, cm, b);
    EXPECT_LT(((a.p - b.p) / (2 * h) - gp.dp_dchi.col(i)).norm(), 1e-7);
    EXPECT_LT((test::rotationDelta(a.R, b.R) / (2 * h) - gp.dw_dchi.col(i)).norm(), 1e-6);
  }
  NonlinearBounds nb;
  surfaceNonlinearBounds(m.surface, 0, 0, nb);
  EXPECT_EQ(nb.size(), 0u);
}

TEST(ToolDofs, PresetsAndNames) {
  const auto g = gripperToolDofs();
  EXPECT_STREQ(toolDofName(g[0]), "phi_x");
  EXPECT_STREQ(toolDofName(g[1]), "phi_z");
  EXPECT_STREQ(toolDofName(g[2]), "theta_x");
  EXPECT_STREQ(toolDofName(suctionToolDofs()[0]), "theta_z");
  static_assert(ManifoldFor<GripperDims>::kToolDofs == 3 && ManifoldFor<SuctionDims>::kToolDofs == 1);
}

}  // namespace
}  // namespace ramo
