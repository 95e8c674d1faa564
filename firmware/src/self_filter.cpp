#include "ramo/firmware/self_filter.hpp"

#include <algorithm>
#include <cmath>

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

template class SelfFilter<6>;
template class SelfFilter<7>;

}  // namespace ramo::firmware
