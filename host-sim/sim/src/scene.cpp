#include "ramo/sim/scene.hpp"

#include <algorithm>
#include <cmath>

namespace ramo::sim {

namespace {
constexpr double kPiD = 3.14159265358979323846;

Vec3 boxClosestOutside(const Vec3& half, const Vec3& local) { return local.cwiseMax(-half).cwiseMin(half); }
}  // namespace

Vec3 pathPosition(const std::vector<Waypoint>& path, double t) {
  if (path.empty()) return Vec3::Zero();
  if (t <= path.front().t) return path.front().position;
  for (std::size_t i = 1; i < path.size(); ++i) {
    if (t <= path[i].t) {
      const double a = (t - path[i - 1].t) / (path[i].t - path[i - 1].t);
      return (1.0 - a) * path[i - 1].position + a * path[i].position;
    }
  }
  return path.back().position;
}

bool visibleAt(const MovingSolid& m, double t) { return t >= m.visible_from && t <= m.visible_to; }

Pose objectPoseAt(const Pose& start, const std::vector<ObjectMove>& moves, double t) {
  Pose cur = start;
  for (const ObjectMove& m : moves) {
    if (t < m.t) break;
    const double a = m.duration > 0.0 ? std::min(1.0, (t - m.t) / m.duration) : 1.0;
    Pose end = m.pose;
    if (m.relative) {
      end.p = cur.p + m.pose.p;
      end.R = m.pose.R * cur.R;
    }
    Pose next;
    next.p = (1.0 - a) * cur.p + a * end.p;
    const Eigen::Quaterniond q0(cur.R), q1(end.R);
    next.R = q0.slerp(a, q1).toRotationMatrix();
    cur = next;
  }
  return cur;
}

double signedDistance(const PlacedSolid& s, const Vec3& p) {
  const Vec3 l = s.pose.R.transpose() * (p - s.pose.p);
  switch (s.shape.kind) {
    case ShapeKind::kSphere: return l.norm() - s.shape.size.x();
    case ShapeKind::kBox: {
      const Vec3 half = s.shape.size / 2.0;
      const Vec3 q = l.cwiseAbs() - half;
      const double outside = q.cwiseMax(0.0).norm();
      const double inside = std::min(q.maxCoeff(), 0.0);
      return outside + inside;
    }
    case ShapeKind::kCylinder: {
      const double r = s.shape.size.x(), h = s.shape.size.y() / 2.0;
      const double dr = std::hypot(l.x(), l.y()) - r, dz = std::abs(l.z()) - h;
      const double outside = std::hypot(std::max(dr, 0.0), std::max(dz, 0.0));
      return outside + std::min(std::max(dr, dz), 0.0);
    }
  }
  return 0.0;
}

Vec3 closestPoint(const PlacedSolid& s, const Vec3& p) {
  const Vec3 l = s.pose.R.transpose() * (p - s.pose.p);
  Vec3 c = l;
  switch (s.shape.kind) {
    case ShapeKind::kSphere: {
      const double n = l.norm();
      c = n > 1e-12 ? Vec3(l * (s.shape.size.x() / n)) : Vec3(0.0, 0.0, s.shape.size.x());
      if (n < s.shape.size.x()) c = l;
      break;
    }
    case ShapeKind::kBox: c = boxClosestOutside(s.shape.size / 2.0, l); break;
    case ShapeKind::kCylinder: {
      const double r = s.shape.size.x(), h = s.shape.size.y() / 2.0;
      const double rr = std::hypot(l.x(), l.y());
      c.z() = std::clamp(l.z(), -h, h);
      if (rr > r) {
        c.x() = l.x() * r / rr;
        c.y() = l.y() * r / rr;
      }
      break;
    }
  }
  return s.pose * c;
}

double cellDistance(const PlacedSolid& s, const Vec3& origin, const Vec3& n, double fov) {
  // Ray march by sphere tracing on the signed distance: exact for convex solids.
  double t = 0.0;
  for (int it = 0; it < 64; ++it) {
    const double d = signedDistance(s, origin + t * n);
    if (d < 1e-4) return t;
    t += d;
    if (t > 5.0) break;
  }
  const Vec3 c = closestPoint(s, origin);
  const Vec3 v = c - origin;
  const double d = v.norm();
  if (d < 1e-9) return 0.0;
  const double cosang = v.dot(n) / d;
  if (cosang >= std::cos(fov)) return d;
  return -1.0;
}

double sampledArea(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::kSphere: return 4.0 * kPiD * s.size.x() * s.size.x();
    case ShapeKind::kBox: return 2.0 * (s.size.x() * s.size.y() + s.size.x() * s.size.z() + s.size.y() * s.size.z());
    case ShapeKind::kCylinder: return 2.0 * kPiD * s.size.x() * (s.size.x() + s.size.y());
  }
  return 0.0;
}

double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(1e-12, ab.squaredNorm()), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

double capsuleArea(double length, double r) { return 2.0 * kPiD * r * length + 4.0 * kPiD * r * r; }

void sampleCapsule(const Vec3& a, const Vec3& b, double r, double density, double sigma, SensorRng& rng,
                   std::vector<Vec3>& out) {
  const Vec3 ab = b - a;
  const double len = ab.norm();
  const Vec3 z = len > 1e-12 ? Vec3(ab / len) : Vec3::UnitZ();
  const Vec3 x = z.unitOrthogonal(), y = z.cross(x);
  const double x_area = capsuleArea(len, r) * density;
  int n = static_cast<int>(x_area);
  if (rng.uniform() < x_area - n) ++n;  // stochastic rounding
  const double side = 2.0 * kPiD * r * len, total = capsuleArea(len, r);
  for (int i = 0; i < n; ++i) {
    Vec3 normal, at;
    if (rng.uniform() * total < side) {  // the side
      const double ang = kPiD * rng.symmetric();
      const double t = rng.uniform();
      normal = std::cos(ang) * x + std::sin(ang) * y;
      at = a + t * ab;
    } else {  // a cap: uniform on the sphere, the half beyond its end
      const double w = rng.symmetric(), ang = kPiD * rng.symmetric(), rho = std::sqrt(std::max(0.0, 1.0 - w * w));
      normal = rho * std::cos(ang) * x + rho * std::sin(ang) * y + w * z;
      at = w >= 0.0 ? b : a;
    }
    if (normal.z() < -0.7) continue;  // faces down: not seen from above
    Vec3 p = at + r * normal;
    if (sigma > 0.0) {
      const double nx = rng.gauss(), ny = rng.gauss(), nz = rng.gauss();  // sequenced: deterministic order
      p += sigma * Vec3(nx, ny, nz);
    }
    out.push_back(p);
  }
}

namespace {
/// Radius of a sphere about the solid's origin that holds it.
double boundingRadius(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::kSphere: return s.size.x();
    case ShapeKind::kBox: return 0.5 * s.size.norm();
    case ShapeKind::kCylinder: return std::hypot(s.size.x(), 0.5 * s.size.y());
  }
  return 0.0;
}
}  // namespace

void sampleSurface(const PlacedSolid& s, double density, double sigma, SensorRng& rng, std::vector<Vec3>& out,
                   const std::vector<const PlacedSolid*>& hidden_by) {
  const auto u = [](SensorRng& r) { return r.symmetric(); };
  const auto g = [](SensorRng& r) { return r.gauss(); };
  auto count = [&](double area) {
    const double x = area * density;
    int n = static_cast<int>(x);
    if (u(rng) * 0.5 + 0.5 < x - n) ++n;  // stochastic rounding
    return n;
  };
  std::vector<double> hidden_r;
  for (const PlacedSolid* h : hidden_by) hidden_r.push_back(boundingRadius(h->shape) + 1e-6);
  auto emit = [&](const Vec3& local) {
    Vec3 w = s.pose * local;
    for (std::size_t i = 0; i < hidden_by.size(); ++i) {
      if ((w - hidden_by[i]->pose.p).norm() <= hidden_r[i] && signedDistance(*hidden_by[i], w) < 1e-6) return;
    }
    if (sigma > 0.0) {
      const double nx = g(rng), ny = g(rng), nz = g(rng);  // sequenced: deterministic order
      w += sigma * Vec3(nx, ny, nz);
    }
    out.push_back(w);
  };
  const Vec3 down_local = s.pose.R.transpose() * Vec3(0.0, 0.0, -1.0);
  auto facesDown = [&](const Vec3& normal_local) { return normal_local.dot(down_local) > 0.7; };
  switch (s.shape.kind) {
    case ShapeKind::kSphere: {
      const double r = s.shape.size.x();
      const int n = count(sampledArea(s.shape));
      for (int i = 0; i < n; ++i) {
        const double z = u(rng), a = kPiD * u(rng), rho = std::sqrt(std::max(0.0, 1.0 - z * z));
        const Vec3 v(rho * std::cos(a), rho * std::sin(a), z);  // uniform on the sphere
        if (v.dot(down_local) > 0.7) continue;
        emit(r * v);
      }
      break;
    }
    case ShapeKind::kBox: {
      const Vec3 h = s.shape.size / 2.0;
      for (int axis = 0; axis < 3; ++axis) {
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        const double area = s.shape.size[a1] * s.shape.size[a2];
        for (double sign : {1.0, -1.0}) {
          Vec3 normal = Vec3::Zero();
          normal[axis] = sign;
          if (facesDown(normal)) continue;
          const int n = count(area);
          for (int i = 0; i < n; ++i) {
            Vec3 l;
            l[axis] = sign * h[axis];
            l[a1] = h[a1] * u(rng);
            l[a2] = h[a2] * u(rng);  // separate statements: sequenced
            emit(l);
          }
        }
      }
      break;
    }
    case ShapeKind::kCylinder: {
      const double r = s.shape.size.x(), hh = s.shape.size.y() / 2.0;
      const int n_side = count(2.0 * kPiD * r * s.shape.size.y());
      for (int i = 0; i < n_side; ++i) {
        const double a = kPiD * u(rng);
        const double z = hh * u(rng);
        emit(Vec3(r * std::cos(a), r * std::sin(a), z));
      }
      for (double sign : {1.0, -1.0}) {
        if (facesDown(Vec3(0.0, 0.0, sign))) continue;
        const int n = count(kPiD * r * r);
        for (int i = 0; i < n; ++i) {
          const double a = kPiD * u(rng);
          const double rr = r * std::sqrt(0.5 * u(rng) + 0.5);
          emit(Vec3(rr * std::cos(a), rr * std::sin(a), sign * hh));
        }
      }
      break;
    }
  }
}

}  // namespace ramo::sim
