// The index hand-off under a concurrent builder: the control thread must only ever see
// complete, consistent indexes and never wait. Run it under ThreadSanitizer too (tsan preset).
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "ramo/core/collision/cloud_index.hpp"

namespace ramo::collision {
namespace {

constexpr int kCap = 4096;

// Generation g has 50 + (g % 37) * 25 points, every point (g, i, -g).
int pointsOf(std::uint64_t g) { return 50 + static_cast<int>(g % 37) * 25; }

TEST(CloudIndexExchangeStress, ConsumerNeverSeesAHalfBuiltIndex) {
  CloudIndexExchange<kCap> x;
  std::atomic<bool> stop{false};
  std::atomic<bool> build_failed{false};
  std::atomic<std::uint64_t> published{0};
  constexpr std::uint64_t kGenerations = 1000;
  std::thread builder([&] {
    std::vector<Vec3> pts(kCap);
    for (std::uint64_t g = 1; g <= kGenerations && !stop.load(std::memory_order_relaxed); ++g) {
      const int n = pointsOf(g);
      for (int i = 0; i < n; ++i)
        pts[static_cast<std::size_t>(i)] = Vec3(static_cast<double>(g), i, -static_cast<double>(g));
      auto& b = x.back();
      if (b.build(pts.data(), n) != CloudBuildStatus::kOk) build_failed = true;
      b.setStamp(g);
      x.publish();
      published.store(g, std::memory_order_relaxed);
    }
  });
  std::uint64_t last = 0;
  long cycles = 0, changes = 0;  // cycles: iterations of the consumer loop
  bool consistent = true;
  // Spin like a control loop until the builder is done and its last index was seen.
  while (last < kGenerations && !(published.load(std::memory_order_relaxed) == kGenerations && last == kGenerations)) {
    ++cycles;
    const auto& idx = x.acquire();
    const std::uint64_t g = idx.stamp();
    if (g == last) {
      std::this_thread::yield();  // leave the builder CPU on a loaded 2-core box (and under qemu)
      continue;
    }
    ++changes;
    if (g < last || idx.size() != pointsOf(g)) consistent = false;
    // Every stored point belongs to generation g, and a query works on it.
    for (int i = 0; i < idx.size(); i += 37) {
      const Vec3& p = idx.points()[i];
      if (p.x() != static_cast<double>(g) || p.z() != -static_cast<double>(g)) consistent = false;
    }
    Vec3 q;
    double d2 = 0;
    if (!idx.nearest(Vec3(static_cast<double>(g), 3.2, -static_cast<double>(g)), 1.0, q, d2) || q.y() != 3.0)
      consistent = false;
    last = g;
    if (!consistent) break;
  }
  stop = true;
  builder.join();
  EXPECT_FALSE(build_failed.load());
  EXPECT_TRUE(consistent) << "at generation " << last;
  EXPECT_EQ(last, kGenerations);
  EXPECT_GT(changes, 1);
  EXPECT_GT(cycles, changes);
}

}  // namespace
}  // namespace ramo::collision
