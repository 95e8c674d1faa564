// The manifold's per-cycle functions allocate nothing: goal pose + Jacobians, the
// normal frame (including the blend band and the fallbacks), bound rows and sampling.
#include <gtest/gtest.h>

#include "../support/manifolds.hpp"
#include "alloc_guard.hpp"

namespace ramo {
namespace {

using namespace manifold;

template <int T>
double exercise(const ToolDofSet<T>& tool, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  // Built before the guard (start-up may allocate; nothing here does, but keep it honest).
  std::array<AllowableManifold<T>, test::kShippedSurfaceCount> ms;
  for (int i = 0; i < test::kShippedSurfaceCount; ++i) {
    ms[static_cast<std::size_t>(i)] = test::makeManifold<T>(test::shippedSurface(i), tool);
    ms[static_cast<std::size_t>(i)].reference_obj = test::randomRotation(rng);
  }
  const Pose obj = test::randomPose(rng);
  GoalPose<T> gp;
  ManifoldRows<T> rows;
  typename AllowableManifold<T>::Chi chi;
  double acc = 0.0;
  int statuses = 0;
  test::AllocGuard g;
  for (std::uint64_t k = 0; k < 2000; ++k) {
    const auto& m = ms[k % ms.size()];
    if (!sampleChi(m, k, chi)) continue;
    statuses += static_cast<int>(goalPose(m, obj, chi, gp));
    manifoldRows(m, chi, rows);
    acc += gp.p.sum() + gp.dw_dchi.sum() + gp.dp_dobject.sum() + rows.rows[0].value;
  }
  // The fallbacks too: a sphere pole and an exactly parallel x_0.
  Eigen::Vector2d pole(0.1, 0.5 * test::kPi);
  NormalFrame f;
  statuses += static_cast<int>(normalFrame(Sphere{0.05}.evaluate(pole[0], pole[1]), Mat3::Identity(), f));
  statuses += static_cast<int>(normalFrame(PlanePatch{}.evaluate(0, 0), so3::rotY(test::kPi / 2), f));
  acc += f.R.sum();
  EXPECT_EQ(g.allocations(), 0);
  EXPECT_LE(statuses, 0);
  return acc;
}

TEST(AllocManifold, GripperAllocatesNothing) { EXPECT_TRUE(std::isfinite(exercise<3>(gripperToolDofs(), 1))); }
TEST(AllocManifold, SuctionAllocatesNothing) { EXPECT_TRUE(std::isfinite(exercise<1>(suctionToolDofs(), 2))); }

}  // namespace
}  // namespace ramo
