#pragma once
/// Point-cloud index for the sphere-to-cloud distances of constraint 7 (eq. 21-22).
///
/// `CloudIndex<Capacity>` is an implicit, balanced k-d tree: the points are permuted in
/// place with std::nth_element (median split on the widest side of the node's cell), the
/// node ranges follow from index arithmetic (children of node i are 2i+1 and 2i+2, no
/// pointers), and every node stores the tight bounding box of its points. A query visits
/// the nearer child first and skips any node whose box is farther than the best point so
/// far (initially the influence distance); tight boxes prune well on surface clouds,
/// whose cells are mostly empty space. Storage for `Capacity` points is allocated once
/// by the constructor; build() and every query then allocate nothing and never throw.
///
/// `CloudIndexExchange<Capacity>` hands indexes from a builder thread to the control
/// thread without locks (triple buffer): the builder fills the back slot and publishes it
/// with one atomic exchange (release); the control thread picks up the newest published
/// slot with one atomic exchange (acquire) at the start of its cycle. Neither side ever
/// waits, and the control thread never sees a slot that is being built.

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <memory>

#include "ramo/core/collision/cloud_build_status.hpp"
#include "ramo/core/collision/hull.hpp"
#include "ramo/core/collision/proximity.hpp"

namespace ramo::collision {

template <int Capacity>
class CloudIndex {
 public:
  static_assert(Capacity >= 1 && Capacity <= (1 << 26), "capacity out of range");
  static constexpr int kCapacity = Capacity;
  static constexpr int kLeafSize = 16;  ///< at most this many points per leaf

  /// Allocates the storage (start-up only).
  CloudIndex()
      : points_(std::make_unique<Vec3[]>(static_cast<std::size_t>(Capacity))), boxes_(std::make_unique<Box[]>(kMaxNodes)) {}
  CloudIndex(const CloudIndex&) = delete;
  CloudIndex& operator=(const CloudIndex&) = delete;

  /// Copies the finite points among points[0..n) into the index and builds the tree.
  /// Non-finite points are skipped and counted (skipped()). O(n log n), no allocation.
  [[nodiscard]] CloudBuildStatus build(const Vec3* points, int n);

  [[nodiscard]] int size() const { return size_; }
  [[nodiscard]] int skipped() const { return skipped_; }
  /// Stamp set by the producer (e.g. sensor time or a counter); 0 for a fresh index.
  [[nodiscard]] std::uint64_t stamp() const { return stamp_; }
  void setStamp(std::uint64_t s) { stamp_ = s; }
  /// Axis-aligned bounds of the points (m); meaningless when size() == 0.
  [[nodiscard]] const Vec3& boundsMin() const { return bmin_; }
  [[nodiscard]] const Vec3& boundsMax() const { return bmax_; }
  /// The stored points (in tree order), size() of them.
  [[nodiscard]] const Vec3* points() const { return points_.get(); }

  /// Nearest stored point to `c` strictly closer than `max_dist` (m). Returns false when
  /// there is none; otherwise writes the point and its squared distance.
  [[nodiscard]] bool nearest(const Vec3& c, double max_dist, Vec3& point, double& dist2) const;

  /// Distance of a sphere to the cloud (eq. 21): the nearest point p with
  /// ||c - p|| - r < influence (m); d = ||c - p|| - r, dd/dc = (c - p)/||c - p||.
  /// When c coincides with p (||c - p|| < 1e-12 m) the gradient is +z and `degenerate` is set.
  [[nodiscard]] bool query(const WorldSphere& s, double influence, Proximity& out) const;

  /// query() for spheres[0..n); returns how many were found. Hull spheres are usually
  /// next to each other, so each search starts from the previous sphere's nearest point
  /// as its bound (same results as query(), up to ties at exactly equal distance).
  int queryBatch(const WorldSphere* spheres, int n, double influence, Proximity* out) const;

 private:
  static constexpr int maxDepth() {
    int d = 0;
    while ((Capacity + (1 << d) - 1) / (1 << d) > kLeafSize) ++d;
    return d;
  }
  static constexpr int kMaxDepth = maxDepth();
  static constexpr std::size_t kMaxNodes = (std::size_t{2} << kMaxDepth) - 1;  // complete tree of depth kMaxDepth

  struct Box {
    Vec3 lo, hi;
  };
  struct Best {
    double d2;
    int index;
  };

  static double boxDistance2(const Box& b, const Vec3& q) {
    double d2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double d = std::max(std::max(b.lo[i] - q[i], q[i] - b.hi[i]), 0.0);
      d2 += d * d;
    }
    return d2;
  }
  [[nodiscard]] int nearestIndex(const Vec3& c, double max_dist, int hint, double& dist2) const;
  [[nodiscard]] bool sphereResult(const WorldSphere& s, int index, double d2, Proximity& out) const;
  void buildNode(std::size_t node, int depth, int lo, int hi, Vec3 cmin, Vec3 cmax);
  void searchNode(std::size_t node, int depth, int lo, int hi, const Vec3& q, Best& best) const;

  std::unique_ptr<Vec3[]> points_;
  std::unique_ptr<Box[]> boxes_;  // per node, tight bounds of its points
  int size_ = 0;
  int skipped_ = 0;
  int depth_ = 0;
  std::uint64_t stamp_ = 0;
  Vec3 bmin_ = Vec3::Zero();
  Vec3 bmax_ = Vec3::Zero();
};

template <int Capacity>
CloudBuildStatus CloudIndex<Capacity>::build(const Vec3* points, int n) {
  int m = 0;
  int skipped = 0;
  size_ = 0;
  for (int i = 0; i < n; ++i) {
    const Vec3& p = points[i];
    if (!p.allFinite()) {
      ++skipped;
      continue;
    }
    if (m == Capacity) {
      skipped_ = skipped;
      return CloudBuildStatus::kOverCapacity;
    }
    points_[static_cast<std::size_t>(m++)] = p;
  }
  skipped_ = skipped;
  depth_ = 0;
  while ((m + (1 << depth_) - 1) / (1 << depth_) > kLeafSize) ++depth_;
  if (m > 0) {
    bmin_ = points_[0];
    bmax_ = points_[0];
    for (int i = 1; i < m; ++i) {
      bmin_ = bmin_.cwiseMin(points_[static_cast<std::size_t>(i)]);
      bmax_ = bmax_.cwiseMax(points_[static_cast<std::size_t>(i)]);
    }
    buildNode(0, 0, 0, m, bmin_, bmax_);
  }
  size_ = m;
  return CloudBuildStatus::kOk;
}

template <int Capacity>
void CloudIndex<Capacity>::buildNode(std::size_t node, int depth, int lo, int hi, Vec3 cmin, Vec3 cmax) {
  Vec3* base = points_.get();
  Box& box = boxes_[node];
  if (depth == depth_) {
    box.lo = base[lo];
    box.hi = base[lo];
    for (int i = lo + 1; i < hi; ++i) {
      box.lo = box.lo.cwiseMin(base[i]);
      box.hi = box.hi.cwiseMax(base[i]);
    }
    return;
  }
  int axis = 0;
  const Vec3 ext = cmax - cmin;
  if (ext.y() > ext[axis]) axis = 1;
  if (ext.z() > ext[axis]) axis = 2;
  const int mid = lo + (hi - lo) / 2;
  std::nth_element(base + lo, base + mid, base + hi,
                   [axis](const Vec3& a, const Vec3& b) { return a[axis] < b[axis]; });
  const double s = base[mid][axis];
  Vec3 lmax = cmax;
  lmax[axis] = s;
  Vec3 rmin = cmin;
  rmin[axis] = s;
  buildNode(2 * node + 1, depth + 1, lo, mid, cmin, lmax);
  buildNode(2 * node + 2, depth + 1, mid, hi, rmin, cmax);
  const Box& l = boxes_[2 * node + 1];
  const Box& r = boxes_[2 * node + 2];
  box.lo = l.lo.cwiseMin(r.lo);
  box.hi = l.hi.cwiseMax(r.hi);
}

template <int Capacity>
void CloudIndex<Capacity>::searchNode(std::size_t node, int depth, int lo, int hi, const Vec3& q, Best& best) const {
  if (depth == depth_) {
    const Vec3* p = points_.get();
    for (int i = lo; i < hi; ++i) {
      const Vec3& x = p[static_cast<std::size_t>(i)];
      const double dx = q.x() - x.x(), dy = q.y() - x.y(), dz = q.z() - x.z();
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (d2 < best.d2) {
        best.d2 = d2;
        best.index = i;
      }
    }
    return;
  }
  const int mid = lo + (hi - lo) / 2;
  const std::size_t l = 2 * node + 1, r = 2 * node + 2;
  const double dl = boxDistance2(boxes_[l], q);
  const double dr = boxDistance2(boxes_[r], q);
  if (dl <= dr) {
    if (dl < best.d2) searchNode(l, depth + 1, lo, mid, q, best);
    if (dr < best.d2) searchNode(r, depth + 1, mid, hi, q, best);
  } else {
    if (dr < best.d2) searchNode(r, depth + 1, mid, hi, q, best);
    if (dl < best.d2) searchNode(l, depth + 1, lo, mid, q, best);
  }
}

template <int Capacity>
int CloudIndex<Capacity>::nearestIndex(const Vec3& c, double max_dist, int hint, double& dist2) const {
  if (size_ == 0 || !(max_dist > 0.0)) return -1;
  Best best{max_dist * max_dist, -1};
  if (!(boxDistance2(boxes_[0], c) < best.d2)) return -1;
  if (hint >= 0) {
    const double h2 = (c - points_[static_cast<std::size_t>(hint)]).squaredNorm();
    if (h2 < best.d2) best = Best{h2, hint};
  }
  searchNode(0, 0, 0, size_, c, best);
  dist2 = best.d2;
  return best.index;
}

template <int Capacity>
bool CloudIndex<Capacity>::nearest(const Vec3& c, double max_dist, Vec3& point, double& dist2) const {
  const int i = nearestIndex(c, max_dist, -1, dist2);
  if (i < 0) return false;
  point = points_[static_cast<std::size_t>(i)];
  return true;
}

template <int Capacity>
bool CloudIndex<Capacity>::sphereResult(const WorldSphere& s, int index, double d2, Proximity& out) const {
  out.found = index >= 0;
  if (!out.found) return false;
  out.point = points_[static_cast<std::size_t>(index)];
  const double n = std::sqrt(d2);
  out.distance = n - s.radius;
  out.degenerate = !(n >= 1e-12);
  out.gradient = out.degenerate ? Vec3::UnitZ() : Vec3((s.centre - out.point) / n);
  return true;
}

template <int Capacity>
bool CloudIndex<Capacity>::query(const WorldSphere& s, double influence, Proximity& out) const {
  double d2 = 0.0;
  const int i = nearestIndex(s.centre, s.radius + influence, -1, d2);
  return sphereResult(s, i, d2, out);
}

template <int Capacity>
int CloudIndex<Capacity>::queryBatch(const WorldSphere* spheres, int n, double influence, Proximity* out) const {
  int found = 0;
  int hint = -1;
  for (int k = 0; k < n; ++k) {
    double d2 = 0.0;
    const int i = nearestIndex(spheres[k].centre, spheres[k].radius + influence, hint, d2);
    if (sphereResult(spheres[k], i, d2, out[k])) {
      ++found;
      hint = i;
    }
  }
  return found;
}

/// Lock-free single-producer / single-consumer hand-off of CloudIndex slots (triple buffer).
/// Producer (builder thread): `CloudIndex& back = x.back(); back.build(...); x.publish();`
/// Consumer (control thread, once per cycle): `const CloudIndex& idx = x.acquire();`
/// `idx` stays valid and unchanged until the consumer's next acquire(). Exactly one
/// producer thread and one consumer thread.
template <int Capacity>
class CloudIndexExchange {
 public:
  using Index = CloudIndex<Capacity>;

  /// Allocates the three slots (start-up only). The consumer starts on an empty index.
  CloudIndexExchange() {
    for (auto& s : slots_) s = std::make_unique<Index>();
  }

  /// Producer: the slot to build into (never read by the consumer until published).
  [[nodiscard]] Index& back() { return *slots_[back_]; }

  /// Producer: make back() the newest index; the producer gets another free slot.
  void publish() {
    const unsigned prev = state_.exchange(static_cast<unsigned>(back_) | kFresh, std::memory_order_acq_rel);
    back_ = prev & kSlotMask;
  }

  /// Consumer: the newest published index (or the one held so far when nothing new was
  /// published). Wait-free: one load and at most one exchange.
  [[nodiscard]] const Index& acquire() {
    if ((state_.load(std::memory_order_relaxed) & kFresh) != 0u) {
      const unsigned prev = state_.exchange(static_cast<unsigned>(front_), std::memory_order_acq_rel);
      front_ = prev & kSlotMask;
      acquired_published_ = true;
    }
    return *slots_[front_];
  }

  /// Consumer: true once acquire() has returned a published index (not the empty start one).
  [[nodiscard]] bool acquiredPublished() const { return acquired_published_; }

  /// Consumer: true when a newer index is waiting for acquire().
  [[nodiscard]] bool hasNew() const { return (state_.load(std::memory_order_relaxed) & kFresh) != 0u; }

 private:
  static constexpr unsigned kFresh = 4u;
  static constexpr unsigned kSlotMask = 3u;
  std::array<std::unique_ptr<Index>, 3> slots_;
  std::atomic<unsigned> state_{1u};  // middle slot | kFresh when it holds an unread index
  bool acquired_published_ = false;  // consumer side only
  std::size_t back_ = 2;             // owned by the producer
  std::size_t front_ = 0;            // owned by the consumer
};

/// The deployments' capacity (DimsBase::kCloudCapacity) is instantiated once in core.
extern template class CloudIndex<131072>;

}  // namespace ramo::collision
