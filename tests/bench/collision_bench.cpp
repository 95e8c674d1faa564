// Point-cloud index (build, 20 sphere queries) against nanoflann, and convex sphere-box
// distances (GJK + libccd, libccd MPR) against the closed form, in the same run.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "../support/nanoflann_cloud.hpp"
#include "ramo/core/collision/cloud_index.hpp"
#include "ramo/core/collision/convex.hpp"

namespace {

using ramo::Vec3;
using Index = ramo::collision::CloudIndex<131072>;
constexpr int kPoints = 50000;
constexpr double kInfluence = 0.1;  // m
constexpr double kRadius = 0.03;    // m

// 50 000 points on the floor and walls of a 0.4 x 0.3 x 0.35 m bin plus clutter, 1 mm noise.
const std::vector<Vec3>& binCloud() {
  static const std::vector<Vec3> pts = [] {
    std::mt19937_64 rng(50000);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::normal_distribution<double> n(0.0, 0.001);
    std::vector<Vec3> p;
    p.reserve(kPoints);
    for (int i = 0; i < kPoints; ++i) {
      const double a = u(rng), b = u(rng);
      Vec3 x;
      switch (i % 6) {
        case 0: x = Vec3(-0.2 + 0.4 * a, -0.15 + 0.3 * b, 0.0); break;
        case 1: x = Vec3(-0.2, -0.15 + 0.3 * a, 0.35 * b); break;
        case 2: x = Vec3(0.2, -0.15 + 0.3 * a, 0.35 * b); break;
        case 3: x = Vec3(-0.2 + 0.4 * a, -0.15, 0.35 * b); break;
        case 4: x = Vec3(-0.2 + 0.4 * a, 0.15, 0.35 * b); break;
        default: {  // clutter: a sphere of r = 0.04 at (0, -0.05, 0.06)
          const double th = 2 * M_PI * a, z = 2 * b - 1, s = std::sqrt(1 - z * z);
          x = Vec3(0.04 * s * std::cos(th), -0.05 + 0.04 * s * std::sin(th), 0.06 + 0.04 * z);
        }
      }
      p.push_back(x + Vec3(n(rng), n(rng), n(rng)));
    }
    return p;
  }();
  return pts;
}

// 64 sets of 20 hull spheres (4 tool + 16 trajectory spheres) approaching into the bin.
const std::vector<std::array<ramo::collision::WorldSphere, 20>>& sphereSets() {
  static const auto sets = [] {
    std::mt19937_64 rng(20);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<std::array<ramo::collision::WorldSphere, 20>> s(64);
    for (auto& set : s) {
      const Vec3 goal(0.1 * u(rng), 0.08 * u(rng), 0.12);
      const Vec3 start(0.3 * u(rng), 0.3 * u(rng), 0.7);
      for (int i = 0; i < 20; ++i) {
        const double t = i / 19.0;
        set[static_cast<std::size_t>(i)] = {goal + t * (start - goal) + 0.02 * Vec3(u(rng), u(rng), u(rng)), kRadius};
      }
    }
    return s;
  }();
  return sets;
}

void BM_Ramo_Build50k(benchmark::State& st) {
  const auto& pts = binCloud();
  auto idx = std::make_unique<Index>();
  for (auto _ : st) {
    const auto s = idx->build(pts.data(), kPoints);
    benchmark::DoNotOptimize(s);
  }
  st.counters["points"] = kPoints;
}
BENCHMARK(BM_Ramo_Build50k)->Unit(benchmark::kMillisecond);

void BM_Nanoflann_Build50k(benchmark::State& st) {
  const auto& pts = binCloud();
  ramo::test::NanoflannCloud cloud{&pts};
  for (auto _ : st) {
    ramo::test::NanoflannTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
    tree.buildIndex();
    benchmark::DoNotOptimize(&tree);
  }
  st.counters["points"] = kPoints;
}
BENCHMARK(BM_Nanoflann_Build50k)->Unit(benchmark::kMillisecond);

void BM_Ramo_20Spheres50k(benchmark::State& st) {
  const auto& pts = binCloud();
  auto idx = std::make_unique<Index>();
  (void)idx->build(pts.data(), kPoints);
  const auto& sets = sphereSets();
  std::array<ramo::collision::Proximity, 20> out;
  std::size_t k = 0;
  long found = 0;
  for (auto _ : st) {
    const auto& s = sets[k++ & 63];
    found += idx->queryBatch(s.data(), 20, kInfluence, out.data());
    benchmark::DoNotOptimize(out.data());
  }
  st.counters["found_per_batch"] = benchmark::Counter(static_cast<double>(found) / static_cast<double>(st.iterations()));
}
BENCHMARK(BM_Ramo_20Spheres50k)->Unit(benchmark::kMicrosecond);

// The same 20 spheres as independent query() calls (no warm start from the neighbour).
void BM_Ramo_20SpheresSingle50k(benchmark::State& st) {
  const auto& pts = binCloud();
  auto idx = std::make_unique<Index>();
  (void)idx->build(pts.data(), kPoints);
  const auto& sets = sphereSets();
  std::array<ramo::collision::Proximity, 20> out;
  std::size_t k = 0;
  long found = 0;
  for (auto _ : st) {
    const auto& s = sets[k++ & 63];
    for (std::size_t i = 0; i < 20; ++i) found += idx->query(s[i], kInfluence, out[i]) ? 1 : 0;
    benchmark::DoNotOptimize(out.data());
  }
  st.counters["found_per_batch"] = benchmark::Counter(static_cast<double>(found) / static_cast<double>(st.iterations()));
}
BENCHMARK(BM_Ramo_20SpheresSingle50k)->Unit(benchmark::kMicrosecond);

void BM_Nanoflann_20Spheres50k(benchmark::State& st) {
  const auto& pts = binCloud();
  ramo::test::NanoflannCloud cloud{&pts};
  ramo::test::NanoflannTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  const auto& sets = sphereSets();
  std::size_t k = 0;
  long found = 0;
  for (auto _ : st) {
    const auto& s = sets[k++ & 63];
    for (const auto& sp : s) {
      std::size_t i = 0;
      double d2 = 0;
      found += ramo::test::nanoflannNearest(tree, sp.centre, sp.radius + kInfluence, i, d2) ? 1 : 0;
      benchmark::DoNotOptimize(d2);
    }
  }
  st.counters["found_per_batch"] = benchmark::Counter(static_cast<double>(found) / static_cast<double>(st.iterations()));
}
BENCHMARK(BM_Nanoflann_20Spheres50k)->Unit(benchmark::kMicrosecond);

// Sphere vs box, centres spread around a rotated box (all within the influence distance).
struct BoxCase {
  ramo::collision::ConvexObstacle box;
  std::vector<ramo::collision::WorldSphere> spheres;
};
const BoxCase& boxCase() {
  static const BoxCase c = [] {
    BoxCase b;
    b.box = ramo::collision::makeBoxObstacle(Vec3(0.2, 0.1, 0.05), ramo::Pose{ramo::so3::rotZ(0.4) * ramo::so3::rotX(0.2), Vec3(0.5, 0, 0.3)});
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    while (b.spheres.size() < 256) {
      const Vec3 q(0.3 * u(rng), 0.2 * u(rng), 0.15 * u(rng));
      const Vec3 e = q.cwiseAbs() - b.box.half_extents;
      if (e.maxCoeff() <= 0.0) continue;  // keep centres outside the box
      b.spheres.push_back({b.box.pose * q, 0.02});
    }
    return b;
  }();
  return c;
}

void BM_Ramo_SphereBoxDistance(benchmark::State& st) {
  const auto& c = boxCase();
  std::size_t k = 0;
  for (auto _ : st) {
    ramo::collision::Proximity p;
    benchmark::DoNotOptimize(distance(c.spheres[k++ & 255], c.box, 0.5, p));
    benchmark::DoNotOptimize(p.distance);
  }
}
BENCHMARK(BM_Ramo_SphereBoxDistance);

void BM_LibccdMpr_SphereBoxDistance(benchmark::State& st) {
  const auto& c = boxCase();
  std::size_t k = 0;
  for (auto _ : st) {
    ramo::collision::Proximity p;
    benchmark::DoNotOptimize(distanceMpr(c.spheres[k++ & 255], c.box, 0.5, p));
    benchmark::DoNotOptimize(p.distance);
  }
}
BENCHMARK(BM_LibccdMpr_SphereBoxDistance);

void BM_LibccdMpr_SphereBoxIntersect(benchmark::State& st) {
  const auto& c = boxCase();
  std::size_t k = 0;
  for (auto _ : st) benchmark::DoNotOptimize(intersects(c.spheres[k++ & 255], c.box));
}
BENCHMARK(BM_LibccdMpr_SphereBoxIntersect);

void BM_ClosedForm_SphereBoxDistance(benchmark::State& st) {
  const auto& c = boxCase();
  std::size_t k = 0;
  for (auto _ : st) {
    const auto& s = c.spheres[k++ & 255];
    const Vec3 q = c.box.pose.R.transpose() * (s.centre - c.box.pose.p);
    const Vec3 e = q.cwiseAbs() - c.box.half_extents;
    benchmark::DoNotOptimize(e.cwiseMax(0.0).norm() - s.radius);
  }
}
BENCHMARK(BM_ClosedForm_SphereBoxDistance);

}  // namespace

BENCHMARK_MAIN();
