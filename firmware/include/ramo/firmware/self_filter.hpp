#pragma once
/// The perception side's self-filter (issue 18, docs/firmware.md "Self-filter"). A depth
/// camera over the cell sees the robot and the object it is sent to; both must leave the
/// cloud before the index is built, or the arm's spheres avoid the arm's own points and the
/// tool the goal. On the perception thread, for each frame (never on the cycle):
///
///  - the robot: the arm's joint positions at the frame's stamp (JointHistory, written by
///    the cycle every cycle and interpolated between the two states around the stamp; a
///    stamp up to `max_joint_lag_ns` after the newest state takes the newest), forward
///    kinematics, and every point within one of the robot's parts grown by `robot_margin`
///    goes. The parts are the arm's surface model (capsules, `robot_model`) and the tool
///    hull, or without a model the link hull's spheres; a model is the better choice: the
///    link hull covers the arm with room to spare, and an obstacle pressed into that room
///    would be removed with the arm's points, so the controller would see it stay at the
///    margin while it goes in (docs/firmware.md, "Self-filter");
///  - the object: every point within the object's solid (in {obj}) grown by
///    `object_margin`, at the newest object pose published before the frame.
///
/// Frames before the first joint state (a static cloud from a file at start-up, a camera
/// that streams before the drives report) pass unfiltered: nothing moves yet, and what the
/// arm's own points do then is hold it, never erase an obstacle. After that, a frame with no
/// joint state near its stamp (older than the history's 1.024 s, a stamp far ahead: the
/// cycle stopped or the clocks disagree) is dropped and counted, not filtered at a guessed
/// pose, which could erase a real obstacle beside the arm; the cloud then goes stale and the
/// supervisor holds. Without an object pose yet the object's points stay (the approach does
/// not start without one).
///
/// What the margins cost: an obstacle point nearer than the margin to a link sphere is removed
/// with the arm's. Keep `robot_margin` below the distance threshold of the link rows (the
/// obstacle is seen, and the arm retreats, before it comes that close) and above the camera's
/// noise plus the arm's travel between the frame's stamp and the state used.

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

#include "ramo/core/chain.hpp"
#include "ramo/core/collision/convex.hpp"
#include "ramo/firmware/perception.hpp"

namespace ramo::firmware {

/// Joint positions by cycle-clock time: one writer (the cycle, wait-free, allocation-free)
/// and one reader (the perception thread), a ring of N states with a sequence number per
/// slot (a seqlock on atomics: a state overwritten while it is read is detected, never torn).
template <int J, int N = 1024>
class JointHistory {
 public:
  using VecJ = Eigen::Matrix<double, J, 1>;

  /// The cycle: records q at `stamp_ns` (stamps must not decrease).
  void push(std::int64_t stamp_ns, const VecJ& q) {
    const std::uint64_t i = head_.load(std::memory_order_relaxed);
    Slot& s = slots_[static_cast<std::size_t>(i % N)];
    s.seq.store(2 * i + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);
    s.stamp.store(stamp_ns, std::memory_order_relaxed);
    for (int j = 0; j < J; ++j) s.q[static_cast<std::size_t>(j)].store(q[j], std::memory_order_relaxed);
    s.seq.store(2 * i + 2, std::memory_order_release);
    head_.store(i + 1, std::memory_order_release);
  }

  /// True before the first push().
  [[nodiscard]] bool empty() const { return head_.load(std::memory_order_acquire) == 0; }

  /// The reader: q at `stamp_ns`, linear between the two states around it; a stamp after the
  /// newest state by at most `max_ahead_ns` takes the newest. False when no state is that
  /// near (none yet, the stamp older than the ring, or too far ahead).
  bool at(std::int64_t stamp_ns, std::int64_t max_ahead_ns, VecJ& q) const {
    const std::uint64_t h = head_.load(std::memory_order_acquire);
    if (h == 0) return false;
    std::int64_t t1 = 0;
    VecJ q1;
    if (!read(h - 1, t1, q1)) return false;
    if (stamp_ns >= t1) {
      if (stamp_ns - t1 > max_ahead_ns) return false;
      q = q1;
      return true;
    }
    const std::uint64_t oldest = h > N ? h - N + 1 : 0;  // slot h % N is the writer's next
    for (std::uint64_t i = h - 1; i-- > oldest;) {
      std::int64_t t0 = 0;
      VecJ q0;
      if (!read(i, t0, q0)) return false;  // overwritten meanwhile: older than the ring
      if (t0 <= stamp_ns) {
        const double a = t1 > t0 ? static_cast<double>(stamp_ns - t0) / static_cast<double>(t1 - t0) : 1.0;
        q = q0 + a * (q1 - q0);
        return true;
      }
      t1 = t0;
      q1 = q0;
    }
    return false;
  }

 private:
  struct Slot {
    std::atomic<std::uint64_t> seq{0};
    std::atomic<std::int64_t> stamp{0};
    std::array<std::atomic<double>, static_cast<std::size_t>(J)> q{};
  };
  bool read(std::uint64_t i, std::int64_t& stamp, VecJ& q) const {
    const Slot& s = slots_[static_cast<std::size_t>(i % N)];
    const std::uint64_t s1 = s.seq.load(std::memory_order_acquire);
    if (s1 != 2 * i + 2) return false;
    stamp = s.stamp.load(std::memory_order_relaxed);
    for (int j = 0; j < J; ++j) q[j] = s.q[static_cast<std::size_t>(j)].load(std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_acquire);
    return s.seq.load(std::memory_order_relaxed) == s1;
  }
  std::array<Slot, static_cast<std::size_t>(N)> slots_{};
  std::atomic<std::uint64_t> head_{0};
};

/// A part of the robot for the filter: a capsule (segment a-b, radius; a sphere when a == b)
/// on chain body `body` (0..J; -1: the tool frame), ends in that frame, m.
struct SelfFilterPart {
  int body = 0;
  Vec3 a = Vec3::Zero(), b = Vec3::Zero();
  double radius = 0.0;
  [[nodiscard]] static SelfFilterPart sphere(int body, const Vec3& c, double r) { return {body, c, c, r}; }
};

struct SelfFilterSettings {
  double robot_margin = 0.005;   ///< m added to every part of the robot
  bool object = false;           ///< remove the object's points (object_solid is set)
  collision::ConvexObstacle object_solid;  ///< sphere, box, cylinder or capsule; pose = in {obj}
  double object_margin = 0.01;   ///< m added around the object's solid
  std::int64_t max_joint_lag_ns = 10'000'000;  ///< a frame this much newer than the newest joint state still takes it
};

/// What happened to each point of a frame (SelfFilter::lastLabels()).
enum class PointLabel : std::uint8_t { kKept = 0, kRobot = 1, kObject = 2 };

/// Totals since start-up, written by the perception thread, readable from any thread.
struct SelfFilterStats {
  std::atomic<std::uint64_t> frames{0};              ///< frames filtered and passed on
  std::atomic<std::uint64_t> before_joints{0};       ///< frames passed unfiltered: no joint state yet
  std::atomic<std::uint64_t> dropped_no_joints{0};   ///< frames dropped: no joint state near the stamp
  std::atomic<std::uint64_t> no_object{0};           ///< frames filtered without an object pose (its points stayed)
  std::atomic<std::uint64_t> points_in{0};           ///< points of the filtered frames
  std::atomic<std::uint64_t> removed_robot{0};       ///< of them, inside a robot sphere + margin
  std::atomic<std::uint64_t> removed_object{0};      ///< of them, inside the object's solid + margin
};

template <int J>
class SelfFilter final : public CloudFilter {
 public:
  using VecJ = Eigen::Matrix<double, J, 1>;
  /// Start-up: copies the chain and the parts, allocates the history and the labels for
  /// `capacity` points.
  SelfFilter(const Chain<J>& chain, std::vector<SelfFilterPart> parts, const SelfFilterSettings& settings,
             int capacity);

  /// The cycle, every cycle: the measured joint positions at `now_ns`. Allocation-free.
  void recordJoints(std::int64_t now_ns, const VecJ& q) { history_->push(now_ns, q); }

  /// The perception thread (PerceptionHandoff::publishCloud): see the file comment.
  int apply(const Vec3* in, int n, std::int64_t stamp_ns, const ObjectSample* object, Vec3* out) override;

  [[nodiscard]] const SelfFilterStats& stats() const { return stats_; }
  /// Per point of the last frame apply() filtered (the perception thread's; the simulator
  /// reads it between frames for its ground-truth counts). Empty after a dropped frame.
  [[nodiscard]] const std::vector<PointLabel>& lastLabels() const { return labels_; }
  [[nodiscard]] const SelfFilterSettings& settings() const { return settings_; }
  [[nodiscard]] int partCount() const { return static_cast<int>(parts_.size()); }

 private:
  Chain<J> chain_;
  ChainData<J> kin_;
  struct WorldPart {
    Vec3 a, ab;  // segment start and a -> b, base frame
    double ab2;  // |ab|^2
    double r2;   // (radius + margin)^2
    Vec3 lo, hi; // bounds of the grown part
  };
  std::vector<SelfFilterPart> parts_;
  std::vector<WorldPart> world_;
  SelfFilterSettings settings_;
  std::unique_ptr<JointHistory<J>> history_;
  std::vector<PointLabel> labels_;
  SelfFilterStats stats_;
};

extern template class SelfFilter<6>;
extern template class SelfFilter<7>;

}  // namespace ramo::firmware
