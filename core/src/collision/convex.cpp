// Convex obstacles: support functions, libccd MPR (intersection, penetration) and a GJK
// point-to-convex distance on the same support functions (see convex.hpp for why).
#include "ramo/core/collision/convex.hpp"

#include <ccd/ccd.h>

#include <cmath>

namespace ramo::collision {

const char* toString(ConvexShape s) {
  switch (s) {
    case ConvexShape::kSphere: return "sphere";
    case ConvexShape::kBox: return "box";
    case ConvexShape::kCapsule: return "capsule";
    case ConvexShape::kCylinder: return "cylinder";
    case ConvexShape::kPointSet: return "point set";
  }
  return "unknown";
}

ConvexObstacle makeSphereObstacle(double radius, const Pose& pose) {
  ConvexObstacle o;
  o.shape = ConvexShape::kSphere;
  o.radius = radius;
  o.pose = pose;
  return o;
}

ConvexObstacle makeBoxObstacle(const Vec3& half_extents, const Pose& pose) {
  ConvexObstacle o;
  o.shape = ConvexShape::kBox;
  o.half_extents = half_extents;
  o.pose = pose;
  return o;
}

ConvexObstacle makeCapsuleObstacle(double radius, double half_length, const Pose& pose) {
  ConvexObstacle o;
  o.shape = ConvexShape::kCapsule;
  o.radius = radius;
  o.half_length = half_length;
  o.pose = pose;
  return o;
}

ConvexObstacle makeCylinderObstacle(double radius, double half_length, const Pose& pose) {
  ConvexObstacle o;
  o.shape = ConvexShape::kCylinder;
  o.radius = radius;
  o.half_length = half_length;
  o.pose = pose;
  return o;
}

bool makePointSetObstacle(const Vec3* points, int n, const Pose& pose, ConvexObstacle& out) {
  if (n < 1 || static_cast<std::size_t>(n) > ConvexObstacle::kMaxPoints) return false;
  out = ConvexObstacle{};
  out.shape = ConvexShape::kPointSet;
  out.pose = pose;
  Vec3 sum = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    if (!out.points.push_back(points[i])) return false;  // not reached: n <= kMaxPoints
    sum += points[i];
  }
  out.centre_local = sum / static_cast<double>(n);
  return true;
}

double margin(const ConvexObstacle& o) {
  return (o.shape == ConvexShape::kSphere || o.shape == ConvexShape::kCapsule) ? o.radius : 0.0;
}

namespace {

Vec3 localSupport(const ConvexObstacle& o, const Vec3& d) {
  switch (o.shape) {
    case ConvexShape::kSphere: return Vec3::Zero();
    case ConvexShape::kCapsule: return {0.0, 0.0, d.z() >= 0.0 ? o.half_length : -o.half_length};
    case ConvexShape::kBox:
      return {d.x() >= 0.0 ? o.half_extents.x() : -o.half_extents.x(),
              d.y() >= 0.0 ? o.half_extents.y() : -o.half_extents.y(),
              d.z() >= 0.0 ? o.half_extents.z() : -o.half_extents.z()};
    case ConvexShape::kCylinder: {
      const double rho = std::hypot(d.x(), d.y());
      const double z = d.z() >= 0.0 ? o.half_length : -o.half_length;
      if (rho < 1e-300) return {0.0, 0.0, z};
      return {o.radius * d.x() / rho, o.radius * d.y() / rho, z};
    }
    case ConvexShape::kPointSet: {
      std::size_t best = 0;
      double best_dot = o.points[0].dot(d);
      for (std::size_t i = 1; i < o.points.size(); ++i) {
        const double v = o.points[i].dot(d);
        if (v > best_dot) {
          best_dot = v;
          best = i;
        }
      }
      return o.points[best];
    }
  }
  return Vec3::Zero();
}

// ---- libccd glue ------------------------------------------------------------------------

struct CcdBall {
  Vec3 centre;
  double radius;
};

Vec3 fromCcd(const ccd_vec3_t* v) { return {v->v[0], v->v[1], v->v[2]}; }
void toCcd(const Vec3& x, ccd_vec3_t* v) {
  v->v[0] = x.x();
  v->v[1] = x.y();
  v->v[2] = x.z();
}

void ccdSupportCore(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  toCcd(coreSupport(*static_cast<const ConvexObstacle*>(obj), fromCcd(dir)), out);
}
void ccdCentreCore(const void* obj, ccd_vec3_t* out) {
  const auto* o = static_cast<const ConvexObstacle*>(obj);
  toCcd(o->pose * o->centre_local, out);
}
void ccdSupportBall(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto* b = static_cast<const CcdBall*>(obj);
  const Vec3 d = fromCcd(dir);
  const double n = d.norm();
  toCcd(n > 0.0 ? Vec3(b->centre + (b->radius / n) * d) : b->centre, out);
}
void ccdCentreBall(const void* obj, ccd_vec3_t* out) { toCcd(static_cast<const CcdBall*>(obj)->centre, out); }

ccd_t makeCcd() {
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = ccdSupportCore;
  ccd.support2 = ccdSupportBall;
  ccd.center1 = ccdCentreCore;
  ccd.center2 = ccdCentreBall;
  ccd.max_iterations = 100;  // bounds the worst case of one query
  ccd.mpr_tolerance = 1e-10;
  return ccd;
}

// ---- GJK point-to-convex ------------------------------------------------------------------

struct Simplex {
  std::array<Vec3, 4> w;
  int n = 0;
};

// Closest point to the origin on triangle abc (Ericson, RTCD 5.1.5); `mask` gets the
// vertices (bits 0..2 = a, b, c) of the feature that holds it.
Vec3 closestOnTriangle(const Vec3& a, const Vec3& b, const Vec3& c, unsigned& mask) {
  const Vec3 ab = b - a, ac = c - a, ap = -a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) {
    mask = 1u;
    return a;
  }
  const Vec3 bp = -b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) {
    mask = 2u;
    return b;
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    mask = 3u;
    return a + (d1 / (d1 - d3)) * ab;
  }
  const Vec3 cp = -c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) {
    mask = 4u;
    return c;
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    mask = 5u;
    return a + (d2 / (d2 - d6)) * ac;
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    mask = 6u;
    return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
  }
  const double denom = va + vb + vc;
  if (!(std::abs(denom) > 0.0)) {  // degenerate (collinear) triangle: best edge
    unsigned m1 = 0, m2 = 0;
    const Vec3 p1 = closestOnTriangle(a, b, b, m1);
    const Vec3 p2 = closestOnTriangle(a, c, c, m2);
    if (p1.squaredNorm() <= p2.squaredNorm()) {
      mask = m1 & 3u;
      return p1;
    }
    mask = (m2 & 1u) | ((m2 & 2u) << 1);
    return p2;
  }
  mask = 7u;
  return a + (vb / denom) * ab + (vc / denom) * ac;
}

Vec3 closestOnSegment(const Vec3& a, const Vec3& b, unsigned& mask) {
  const Vec3 ab = b - a;
  const double den = ab.squaredNorm();
  const double t = den > 0.0 ? -a.dot(ab) / den : 0.0;
  if (t <= 0.0) {
    mask = 1u;
    return a;
  }
  if (t >= 1.0) {
    mask = 2u;
    return b;
  }
  mask = 3u;
  return a + t * ab;
}

void keep(Simplex& s, unsigned mask) {
  Simplex r;
  for (int i = 0; i < s.n; ++i)
    if ((mask >> i) & 1u) r.w[static_cast<std::size_t>(r.n++)] = s.w[static_cast<std::size_t>(i)];
  s = r;
}

// Closest point of conv(s) to the origin; reduces s to the supporting feature. Returns
// false when the origin is inside a (non-degenerate) tetrahedron.
bool solveSimplex(Simplex& s, Vec3& v) {
  unsigned mask = 0;
  switch (s.n) {
    case 1: v = s.w[0]; return true;
    case 2: v = closestOnSegment(s.w[0], s.w[1], mask); keep(s, mask); return true;
    case 3: v = closestOnTriangle(s.w[0], s.w[1], s.w[2], mask); keep(s, mask); return true;
    default: break;
  }
  static constexpr std::array<std::array<int, 3>, 4> kFaces{{{0, 1, 2}, {0, 1, 3}, {0, 2, 3}, {1, 2, 3}}};
  static constexpr std::array<int, 4> kOpposite{3, 2, 1, 0};
  bool inside = true;
  double best = 0.0;
  bool have = false;
  for (std::size_t f = 0; f < 4; ++f) {
    const Vec3& a = s.w[static_cast<std::size_t>(kFaces[f][0])];
    const Vec3& b = s.w[static_cast<std::size_t>(kFaces[f][1])];
    const Vec3& c = s.w[static_cast<std::size_t>(kFaces[f][2])];
    const Vec3& d = s.w[static_cast<std::size_t>(kOpposite[f])];
    const Vec3 nrm = (b - a).cross(c - a);
    const double side_o = nrm.dot(-a), side_d = nrm.dot(d - a);
    const bool outside = side_o * side_d <= 0.0;  // origin not strictly on d's side
    if (!outside) continue;
    inside = false;
    unsigned m = 0;
    const Vec3 p = closestOnTriangle(a, b, c, m);
    if (!have || p.squaredNorm() < best) {
      have = true;
      best = p.squaredNorm();
      v = p;
      mask = 0;
      for (int k = 0; k < 3; ++k)
        if ((m >> k) & 1u) mask |= 1u << kFaces[f][static_cast<std::size_t>(k)];
    }
  }
  if (inside) return false;
  keep(s, mask);
  return true;
}

constexpr int kGjkMaxIterations = 64;
constexpr double kGjkTolerance = 1e-11;  // m, gap between the upper and lower distance bound

// GJK: closest point of K - c to the origin. Returns 1 found (closest in world, |v| > 0),
// 0 when the lower bound exceeds `limit` (m), -1 when c is inside K (or on its surface).
int gjk(const ConvexObstacle& o, const Vec3& c, double limit, Vec3& closest, int& iterations) {
  Simplex s;
  Vec3 v = coreSupport(o, c - o.pose * o.centre_local) - c;
  s.w[0] = v;
  s.n = 1;
  iterations = 0;
  for (int it = 0; it < kGjkMaxIterations; ++it) {
    iterations = it + 1;
    const double vv = v.squaredNorm();
    if (vv < 1e-24) return -1;
    const double vn = std::sqrt(vv);
    const Vec3 w = coreSupport(o, -v) - c;
    const double vw = v.dot(w);
    if (vw > limit * vn) return 0;                 // lower bound v.w/|v| beyond the limit
    if (vv - vw <= kGjkTolerance * vn) break;      // |v| - v.w/|v| <= tolerance
    bool duplicate = false;
    for (int i = 0; i < s.n; ++i) duplicate = duplicate || (s.w[static_cast<std::size_t>(i)] - w).squaredNorm() < 1e-28;
    if (duplicate) break;
    s.w[static_cast<std::size_t>(s.n++)] = w;
    if (!solveSimplex(s, v)) return -1;
  }
  closest = v + c;
  return 1;
}

}  // namespace

Vec3 coreSupport(const ConvexObstacle& o, const Vec3& dir) {
  return o.pose * localSupport(o, o.pose.R.transpose() * dir);
}

bool closestCorePoint(const ConvexObstacle& o, const Vec3& c, Vec3& closest, int& iterations) {
  return gjk(o, c, 1e300, closest, iterations) == 1;
}

bool intersects(const WorldSphere& s, const ConvexObstacle& o) {
  const ccd_t ccd = makeCcd();
  const CcdBall ball{s.centre, s.radius + margin(o)};
  return ccdMPRIntersect(&o, &ball, &ccd) != 0;
}

bool distanceMpr(const WorldSphere& s, const ConvexObstacle& o, double influence, Proximity& out) {
  const ccd_t ccd = makeCcd();
  const CcdBall ball{s.centre, s.radius + margin(o) + influence};
  ccd_real_t depth = 0.0;
  ccd_vec3_t dir, pos;
  out.found = false;
  // Translating the ball by depth * dir separates it from the core: dir points away from the obstacle.
  if (ccdMPRPenetration(&o, &ball, &ccd, &depth, &dir, &pos) != 0 || !(depth > 0.0)) return false;
  out.found = true;
  out.distance = influence - depth;  // d = d_infl - depth
  const Vec3 g = fromCcd(&dir);
  const double gn = g.norm();
  out.degenerate = !(gn > 0.5);
  out.gradient = out.degenerate ? Vec3::UnitZ() : Vec3(g / gn);
  out.point = s.centre - (out.distance + s.radius) * out.gradient;
  return true;
}

bool distance(const WorldSphere& s, const ConvexObstacle& o, double influence, Proximity& out) {
  const double m = margin(o);
  Vec3 p;
  int iterations = 0;
  const int r = gjk(o, s.centre, s.radius + m + influence, p, iterations);
  if (r == 0) {
    out.found = false;
    return false;
  }
  if (r < 0) {
    // The centre is inside the core: libccd MPR penetration (inflation >= 1 mm so the
    // ball has volume even for zero radius).
    if (distanceMpr(s, o, std::max(influence, 1e-3), out)) return out.distance < influence;
    // MPR found no contact although GJK says the centre is inside (numerically on the
    // surface): report the touching penetration rather than nothing.
    out.found = true;
    out.degenerate = true;
    out.distance = -s.radius - m;
    out.gradient = Vec3::UnitZ();
    out.point = s.centre;
    return true;
  }
  const Vec3 diff = s.centre - p;
  const double n = diff.norm();
  out.distance = n - m - s.radius;
  out.found = out.distance < influence;
  out.degenerate = false;
  out.gradient = diff / n;
  out.point = p + m * out.gradient;
  return out.found;
}

}  // namespace ramo::collision
