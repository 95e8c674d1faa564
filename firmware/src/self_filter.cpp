#include "ramo/firmware/self_filter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ramo::firmware {

namespace {

/// True when `p` (the solid's frame) lies within `m` of the solid. Box and cylinder grow by
/// m along each axis (a box or cylinder, not the rounded dilation): a superset that removes
/// at most m·(sqrt 3 - 1) more at the edges, which are the object's.
bool withinSolid(const collision::ConvexObstacle& o, const Vec3& p, double m) {
  switch (o.shape) {
    case collision::ConvexShape::kSphere: return p.squaredNorm() <= (o.radius + m) * (o.radius + m);
    case collision::ConvexShape::kBox:
      return std::abs(p.x()) <= o.half_extents.x() + m && std::abs(p.y()) <= o.half_extents.y() + m &&
             std::abs(p.z()) <= o.half_extents.z() + m;
    case collision::ConvexShape::kCylinder:
      return std::abs(p.z()) <= o.half_length + m &&
             p.x() * p.x() + p.y() * p.y() <= (o.radius + m) * (o.radius + m);
    case collision::ConvexShape::kCapsule: {
      const double z = std::clamp(p.z(), -o.half_length, o.half_length);
      return (p - Vec3(0.0, 0.0, z)).squaredNorm() <= (o.radius + m) * (o.radius + m);
    }
    case collision::ConvexShape::kPointSet: return false;  // not offered by the task loader
  }
  return false;
}

/// Squared distance of p to the segment a + t ab, t in [0, 1].
double segmentDistance2(const Vec3& p, const Vec3& a, const Vec3& ab, double ab2) {
  const double t = ab2 > 0.0 ? std::clamp((p - a).dot(ab) / ab2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).squaredNorm();
}

/// The highest z of the grown capsule (segment a + t ab, squared radius r2) on the vertical
/// line through p's x, y; -inf when the line misses it. The horizontal distance of the line
/// to the segment's point t is a convex quadratic rho2(t); the capsule's top over t is
/// z(t) + sqrt(r2 - rho2(t)), concave where rho2 <= r2, so a golden-section search over that
/// interval finds its maximum.
double capsuleTop(const Vec3& p, const Vec3& a, const Vec3& ab, double r2) {
  const double dx = a.x() - p.x(), dy = a.y() - p.y();
  const double qa = ab.x() * ab.x() + ab.y() * ab.y();  // rho2(t) = qa t^2 + qb t + qc
  const double qb = 2.0 * (dx * ab.x() + dy * ab.y());
  const double qc = dx * dx + dy * dy;
  const double inf = std::numeric_limits<double>::infinity();
  if (qa < 1e-18) {  // a vertical segment (or a sphere): the same horizontal distance everywhere
    return qc <= r2 ? std::max(a.z(), a.z() + ab.z()) + std::sqrt(r2 - qc) : -inf;
  }
  const double disc = qb * qb - 4.0 * qa * (qc - r2);
  if (disc < 0.0) return -inf;
  const double root = std::sqrt(disc);
  double lo = std::max(0.0, (-qb - root) / (2.0 * qa)), hi = std::min(1.0, (-qb + root) / (2.0 * qa));
  if (lo > hi) return -inf;
  const auto top = [&](double t) { return a.z() + t * ab.z() + std::sqrt(std::max(0.0, r2 - (qa * t * t + qb * t + qc))); };
  constexpr double kInvPhi = 0.6180339887498949;
  double x1 = hi - kInvPhi * (hi - lo), x2 = lo + kInvPhi * (hi - lo);
  double f1 = top(x1), f2 = top(x2);
  for (int it = 0; it < 40; ++it) {  // 0.618^40 = 4e-9 of the interval
    if (f1 >= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kInvPhi * (hi - lo);
      f1 = top(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kInvPhi * (hi - lo);
      f2 = top(x2);
    }
  }
  return std::max({f1, f2, top(lo), top(hi)});
}

}  // namespace

template <int J>
SelfFilter<J>::SelfFilter(const Chain<J>& chain, std::vector<SelfFilterPart> parts, const SelfFilterSettings& settings,
                          int capacity)
    : chain_(chain),
      parts_(std::move(parts)),
      world_(parts_.size()),
      settings_(settings),
      history_(std::make_unique<JointHistory<J>>()) {
  labels_.reserve(static_cast<std::size_t>(capacity));
}

template <int J>
int SelfFilter<J>::apply(const Vec3* in, int n, std::int64_t stamp_ns, const ObjectSample* object, Vec3* out) {
  labels_.clear();
  posed_ = false;
  // The robot's parts at the frame's stamp, and their bounding box (most points are outside
  // it and cost one comparison).
  Vec3 lo = Vec3::Constant(1.0), hi = Vec3::Constant(-1.0);  // empty
  if (!parts_.empty()) {
    VecJ q;
    if (history_->empty()) {
      stats_.before_joints.fetch_add(1, std::memory_order_relaxed);
      for (int k = 0; k < n; ++k) out[k] = in[k];
      labels_.assign(static_cast<std::size_t>(n), PointLabel::kKept);
      return n;
    }
    if (!history_->at(stamp_ns, settings_.max_joint_lag_ns, q)) {
      stats_.dropped_no_joints.fetch_add(1, std::memory_order_relaxed);
      return -1;
    }
    forwardKinematics(chain_, kin_, q);
    lo = Vec3::Constant(1e300);
    hi = Vec3::Constant(-1e300);
    for (std::size_t i = 0; i < parts_.size(); ++i) {
      const SelfFilterPart& s = parts_[i];
      const Pose& frame = s.body < 0 ? kin_.tool : kin_.body[static_cast<std::size_t>(s.body)];
      WorldPart& w = world_[i];
      w.a = frame * s.a;
      const Vec3 b = frame * s.b;
      w.ab = b - w.a;
      w.ab2 = w.ab.squaredNorm();
      const double r = s.radius + settings_.robot_margin;
      w.r2 = r * r;
      w.lo = w.a.cwiseMin(b) - Vec3::Constant(r);
      w.hi = w.a.cwiseMax(b) + Vec3::Constant(r);
      lo = lo.cwiseMin(w.lo);
      hi = hi.cwiseMax(w.hi);
    }
    posed_ = true;
    posed_lo_ = lo;
    posed_hi_ = hi;
  }
  Pose solid;  // the object's solid in the base frame
  const bool with_object = settings_.object && object != nullptr;
  if (with_object) {
    solid = object->pose * settings_.object_solid.pose;
  } else if (settings_.object) {
    stats_.no_object.fetch_add(1, std::memory_order_relaxed);
  }
  const Mat3 solid_rt = solid.R.transpose();
  int kept = 0;
  std::uint64_t robot = 0, obj = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3& p = in[k];
    PointLabel label = PointLabel::kKept;
    if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) {
      for (const WorldPart& w : world_) {
        if ((p.array() >= w.lo.array()).all() && (p.array() <= w.hi.array()).all() &&
            segmentDistance2(p, w.a, w.ab, w.ab2) <= w.r2) {
          label = PointLabel::kRobot;
          break;
        }
      }
    }
    if (label == PointLabel::kKept && with_object &&
        withinSolid(settings_.object_solid, solid_rt * (p - solid.p), settings_.object_margin)) {
      label = PointLabel::kObject;
    }
    labels_.push_back(label);
    if (label == PointLabel::kKept) {
      out[kept++] = p;
    } else if (label == PointLabel::kRobot) {
      ++robot;
    } else {
      ++obj;
    }
  }
  stats_.frames.fetch_add(1, std::memory_order_relaxed);
  stats_.points_in.fetch_add(static_cast<std::uint64_t>(n), std::memory_order_relaxed);
  stats_.removed_robot.fetch_add(robot, std::memory_order_relaxed);
  stats_.removed_object.fetch_add(obj, std::memory_order_relaxed);
  return kept;
}

template <int J>
void SelfFilter<J>::clipShadows(const Vec3* points, int n, float* depth) const {
  if (!posed_) return;
  for (int k = 0; k < n; ++k) {
    const Vec3& p = points[k];
    // Only a point over the robot's bounds (in x, y, and not below them) can shadow it.
    if (depth[k] <= 0.0f || p.x() < posed_lo_.x() || p.x() > posed_hi_.x() || p.y() < posed_lo_.y() ||
        p.y() > posed_hi_.y() || p.z() < posed_lo_.z()) {
      continue;
    }
    double h = depth[k];
    for (const WorldPart& w : world_) {
      if (p.x() < w.lo.x() || p.x() > w.hi.x() || p.y() < w.lo.y() || p.y() > w.hi.y() || p.z() - h > w.hi.z() ||
          p.z() < w.lo.z()) {
        continue;
      }
      const double top = capsuleTop(p, w.a, w.ab, w.r2);  // the part's surface under (or at) p
      if (top <= p.z()) h = std::min(h, p.z() - top);
    }
    depth[k] = static_cast<float>(h);
  }
}

template class SelfFilter<6>;
template class SelfFilter<7>;

}  // namespace ramo::firmware
