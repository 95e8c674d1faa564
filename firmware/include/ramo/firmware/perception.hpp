#pragma once
/// Perception hand-off: the object pose and the point cloud arrive on a non-real-time
/// thread, which builds the cloud index there and publishes both without locks; the
/// cycle picks up the newest of each with one atomic exchange (triple buffers, see
/// CloudIndexExchange in core/collision/cloud_index.hpp). Perception older than
/// its limit is reported stale, the object pose and the point cloud each by its own stamp
/// (the acquisition time) and limit: the application then holds, because a controller that
/// avoids what an old cloud showed does not avoid what moved since. No cloud yet is stale.
/// Stamps are ns on the application's cycle clock.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "ramo/core/collision/cloud_index.hpp"
#include "ramo/core/so3.hpp"

namespace ramo::firmware {

/// Single-producer / single-consumer newest-value triple buffer for a small trivially
/// copyable T. Wait-free on both sides, allocation-free.
template <class T>
class LatestValue {
 public:
  /// Producer: publishes a copy of `v`.
  void publish(const T& v) {
    slots_[back_] = v;
    const unsigned prev = state_.exchange(back_ | kFresh, std::memory_order_acq_rel);
    back_ = prev & kMask;
  }
  /// Consumer: copies the newest value into `out`; false when nothing was ever published.
  bool read(T& out) {
    if ((state_.load(std::memory_order_relaxed) & kFresh) != 0u) {
      const unsigned prev = state_.exchange(front_, std::memory_order_acq_rel);
      front_ = prev & kMask;
      has_ = true;
    }
    if (!has_) return false;
    out = slots_[front_];
    return true;
  }

 private:
  static constexpr unsigned kFresh = 4u, kMask = 3u;
  std::array<T, 3> slots_{};
  std::atomic<unsigned> state_{2u};  // the middle slot, not fresh
  unsigned back_ = 0u, front_ = 1u;
  bool has_ = false;
};

struct ObjectSample {
  Pose pose;                  ///< object frame in the robot base frame
  std::int64_t stamp_ns = 0;  ///< acquisition time on the cycle clock
};

/// A filter the producer runs on each cloud frame before the index is built (self_filter.hpp).
class CloudFilter {
 public:
  virtual ~CloudFilter() = default;
  /// Writes the points of in[0..n) to keep into out (room for n) and returns their count, or
  /// -1 to drop the frame. `object`: the newest object pose published before it, or null.
  virtual int apply(const Vec3* in, int n, std::int64_t stamp_ns, const ObjectSample* object, Vec3* out) = 0;
};

template <int CloudCapacity>
class PerceptionHandoff {
 public:
  using Exchange = collision::CloudIndexExchange<CloudCapacity>;
  using Index = collision::CloudIndex<CloudCapacity>;

  /// `max_age_s` <= 0: the object pose never goes stale (static perception from files);
  /// `cloud_max_age_s` the same for the cloud.
  explicit PerceptionHandoff(double max_age_s = 0.0, double cloud_max_age_s = 0.0)
      : exchange_(std::make_unique<Exchange>()), max_age_s_(max_age_s), cloud_max_age_s_(cloud_max_age_s) {}

  // --- producer (non-RT thread) ---
  void publishObject(const Pose& pose, std::int64_t stamp_ns) {
    object_.publish({pose, stamp_ns});
    producer_object_ = {pose, stamp_ns};
    has_producer_object_ = true;
  }
  /// Start-up: every cloud published from now on goes through `filter` first (not owned;
  /// null: none). Allocates the filtered frame's buffer.
  void setFilter(CloudFilter* filter) {
    filter_ = filter;
    filtered_.assign(filter != nullptr ? static_cast<std::size_t>(CloudCapacity) : 0u, Vec3::Zero());
  }
  /// Filters points[0..n) (setFilter), builds the index off the cycle and publishes it
  /// (O(n log n)). kDropped: the filter dropped the frame, the last index stays.
  [[nodiscard]] collision::CloudBuildStatus publishCloud(const Vec3* points, int n, std::int64_t stamp_ns) {
    if (filter_ != nullptr && n <= CloudCapacity) {
      const int kept = filter_->apply(points, n, stamp_ns, has_producer_object_ ? &producer_object_ : nullptr,
                                      filtered_.data());
      if (kept < 0) return collision::CloudBuildStatus::kDropped;
      return build(filtered_.data(), kept, stamp_ns);
    }
    return build(points, n, stamp_ns);
  }

  // --- consumer (the cycle) ---
  /// Newest object pose; false when none yet or older than max_age at `now_ns`.
  bool object(std::int64_t now_ns, Pose& pose) {
    ObjectSample s;
    if (!object_.read(s)) return false;
    pose = s.pose;
    last_stamp_ns_ = s.stamp_ns;
    return max_age_s_ <= 0.0 || static_cast<double>(now_ns - s.stamp_ns) * 1e-9 <= max_age_s_;
  }
  /// Newest cloud index (empty until one is published).
  [[nodiscard]] const Index& cloud() {
    const Index& c = exchange_->acquire();
    cloud_stamp_ns_ = static_cast<std::int64_t>(c.stamp());
    return c;
  }
  /// True when the cloud last returned by cloud() was stamped at most cloud_max_age before
  /// `now_ns` (always with cloud_max_age <= 0; never before a first cloud).
  [[nodiscard]] bool cloudFresh(std::int64_t now_ns) const {
    if (cloud_max_age_s_ <= 0.0) return true;
    if (!exchange_->acquiredPublished()) return false;
    return static_cast<double>(now_ns - cloud_stamp_ns_) * 1e-9 <= cloud_max_age_s_;
  }
  [[nodiscard]] double maxAge() const { return max_age_s_; }
  [[nodiscard]] std::int64_t lastObjectStamp() const { return last_stamp_ns_; }

 private:
  collision::CloudBuildStatus build(const Vec3* points, int n, std::int64_t stamp_ns) {
    Index& back = exchange_->back();
    const collision::CloudBuildStatus st = back.build(points, n);
    back.setStamp(static_cast<std::uint64_t>(stamp_ns));
    exchange_->publish();
    return st;
  }

  std::unique_ptr<Exchange> exchange_;
  LatestValue<ObjectSample> object_;
  // producer side only
  CloudFilter* filter_ = nullptr;
  std::vector<Vec3> filtered_;
  ObjectSample producer_object_;
  bool has_producer_object_ = false;
  double max_age_s_;
  double cloud_max_age_s_;
  std::int64_t last_stamp_ns_ = 0;
  std::int64_t cloud_stamp_ns_ = 0;
};

}  // namespace ramo::firmware
