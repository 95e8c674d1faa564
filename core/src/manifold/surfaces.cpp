#include "ramo/core/manifold/surfaces.hpp"

#include <cmath>

namespace ramo::manifold {
namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

SurfacePoint PlanePatch::evaluate(double u, double v) const {
  SurfacePoint s;
  s.g = center + Vec3(u, v, 0.0);
  s.gu = Vec3::UnitX();
  s.gv = Vec3::UnitY();
  return s;
}

SurfaceDomain PlanePatch::domain() const {
  return {{-0.5 * size_x, 0.5 * size_x, false}, {-0.5 * size_y, 0.5 * size_y, false}};
}

SurfacePoint Disk::evaluate(double u, double v) const {
  SurfacePoint s;
  s.g = Vec3(u, v, height);
  s.gu = Vec3::UnitX();
  s.gv = Vec3::UnitY();
  return s;
}

SurfaceDomain Disk::domain() const { return {{-radius, radius, false}, {-radius, radius, false}}; }

void Disk::nonlinearBounds(double u, double v, NonlinearBounds& out) const {
  out.clear();
  (void)out.push_back({u * u + v * v - radius * radius, 2.0 * u, 2.0 * v});  // fits: empty, capacity >= 1
}

SurfacePoint CylinderSide::evaluate(double u, double v) const {
  const double c = std::cos(u), s = std::sin(u);
  SurfacePoint p;
  p.g = Vec3(radius * c, radius * s, v);
  p.gu = Vec3(-radius * s, radius * c, 0.0);
  p.gv = Vec3::UnitZ();
  p.guu = Vec3(-radius * c, -radius * s, 0.0);
  return p;
}

SurfaceDomain CylinderSide::domain() const { return {{-kPi, kPi, true}, {0.0, height, false}}; }

SurfacePoint Sphere::evaluate(double u, double v) const {
  const double cu = std::cos(u), su = std::sin(u), cv = std::cos(v), sv = std::sin(v);
  const double r = radius;
  SurfacePoint p;
  p.g = r * Vec3(sv, -cv * su, cv * cu);
  p.gu = r * Vec3(0.0, -cv * cu, -cv * su);
  p.gv = r * Vec3(cv, sv * su, -sv * cu);
  p.guu = r * Vec3(0.0, cv * su, -cv * cu);
  p.guv = r * Vec3(0.0, sv * cu, sv * su);
  p.gvv = r * Vec3(-sv, cv * su, -cv * cu);
  return p;
}

SurfaceDomain Sphere::domain() const {
  const double vmax = 0.5 * kPi - kPoleMargin;
  return {{-kPi, kPi, true}, {-vmax, vmax, false}};
}

BoxFace::Axes BoxFace::axes() const {
  switch (face) {
    case BoxFaceId::kPlusX: return {0, 1, 2, 1.0};
    case BoxFaceId::kMinusX: return {0, 2, 1, -1.0};
    case BoxFaceId::kPlusY: return {1, 2, 0, 1.0};
    case BoxFaceId::kMinusY: return {1, 0, 2, -1.0};
    case BoxFaceId::kPlusZ: return {2, 0, 1, 1.0};
    case BoxFaceId::kMinusZ: return {2, 1, 0, -1.0};
  }
  return {2, 0, 1, 1.0};
}

SurfacePoint BoxFace::evaluate(double u, double v) const {
  const Axes a = axes();
  SurfacePoint p;
  p.g[a.normal] = a.sign * 0.5 * size[a.normal];
  p.g[a.t1] = u;
  p.g[a.t2] = v;
  p.gu[a.t1] = 1.0;
  p.gv[a.t2] = 1.0;
  return p;
}

SurfaceDomain BoxFace::domain() const {
  const Axes a = axes();
  return {{-0.5 * size[a.t1], 0.5 * size[a.t1], false}, {-0.5 * size[a.t2], 0.5 * size[a.t2], false}};
}

}  // namespace ramo::manifold
