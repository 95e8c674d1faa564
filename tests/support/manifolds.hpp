#pragma once
// Test helpers for the allowable manifold: the shipped surfaces with bounds, seeded
// random poses and chi_am, and finite-difference Jacobians.
#include <random>

#include "ramo/core/manifold/manifold.hpp"

namespace ramo::test {

inline constexpr double kPi = 3.14159265358979323846;

inline Mat3 randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

inline Pose randomPose(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  Pose p;
  p.R = randomRotation(rng);
  p.p = Vec3(d(rng), d(rng), d(rng));
  return p;
}

/// The shipped surfaces (index 0..4), with dimensions that are not round numbers.
inline manifold::AnySurface shippedSurface(int i) {
  using namespace manifold;
  switch (i) {
    case 0: return PlanePatch{Vec3(0.01, -0.02, 0.03), 0.3, 0.2};
    case 1: return Disk{0.07, 0.12};
    case 2: return CylinderSide{0.045, 0.21};
    case 3: return Sphere{0.06};
    default: return BoxFace{Vec3(0.2, 0.3, 0.1), static_cast<BoxFaceId>(i - 4)};
  }
}
inline constexpr int kShippedSurfaceCount = 10;  // plane, disk, cylinder, sphere, 6 box faces

/// A manifold over `surface` with bounds = the natural domain (angles narrowed so the
/// sphere stays clear of the poles) and tool bounds +-0.05 m / +-0.8 rad.
template <int T>
manifold::AllowableManifold<T> makeManifold(const manifold::AnySurface& surface, const manifold::ToolDofSet<T>& tool,
                                            manifold::TranslationFrame tf = manifold::TranslationFrame::kGoal) {
  manifold::AllowableManifold<T> m;
  m.surface = surface;
  m.tool = tool;
  m.translate_along = tf;
  const manifold::SurfaceDomain d = surface.domain();
  m.bounds.lower[0] = d.u.lower;
  m.bounds.upper[0] = d.u.upper;
  m.bounds.lower[1] = d.v.lower;
  m.bounds.upper[1] = d.v.upper;
  for (int i = 0; i < T; ++i) {
    const double b = tool[i].kind == manifold::ToolDofKind::kTranslation ? 0.05 : 0.8;
    m.bounds.lower[2 + i] = -b;
    m.bounds.upper[2 + i] = b;
  }
  return m;
}

/// Uniform random chi inside the box bounds and nonlinear bounds (rejection).
template <int T>
typename manifold::AllowableManifold<T>::Chi randomChi(const manifold::AllowableManifold<T>& m, std::mt19937_64& rng) {
  typename manifold::AllowableManifold<T>::Chi c;
  for (int attempt = 0; attempt < 1000; ++attempt) {
    for (int i = 0; i < 2 + T; ++i) {
      std::uniform_real_distribution<double> d(m.bounds.lower[i], m.bounds.upper[i]);
      c[i] = d(rng);
    }
    if (manifold::insideBounds(m, c)) return c;
  }
  return c;
}

/// Rotation vector of R1 R0^T (world-frame finite rotation from R0 to R1).
inline Vec3 rotationDelta(const Mat3& R1, const Mat3& R0) { return so3::log(R1 * R0.transpose()); }

}  // namespace ramo::test
