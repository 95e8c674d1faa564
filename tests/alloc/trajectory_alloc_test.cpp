// The per-cycle trajectory evaluations (eq. 1-6, sec. III-B) allocate nothing.
#include <gtest/gtest.h>

#include "../support/trajectory_models.hpp"
#include "alloc_guard.hpp"
#include "ramo/core/dims.hpp"
#include "ramo/core/trajectory/trajectory.hpp"

namespace ramo::traj {
namespace {

TEST(AllocTrajectory, EvaluationsAllocateNothing) {
  auto mm = std::make_unique<MotionModelFor<SuctionDims>>();  // start-up: may allocate
  ASSERT_EQ(mm->load(test::syntheticModel(100, 4)), ModelStatus::kOk);
  const auto def = LocalDeformationFor<SuctionDims>::evenlySpaced();
  OrientationProfile op;
  op.setStart(so3::rotX(3.0));
  ChiTrajFor<SuctionDims> chi = ChiTrajFor<SuctionDims>::Constant(0.02);
  TrajectoryPointFor<SuctionDims> tp;
  MotionModelPoint<4> mp;
  PositionPoint<4, 5> pp;
  double acc = 0.0;
  test::AllocGuard g;
  for (int i = 0; i < 1000; ++i) {
    const double s = -0.05 + 1.1 * i / 999.0;  // includes clamped values
    op.setTarget(so3::rotZ(0.001 * i) * so3::rotX(1.5));
    evaluateTrajectory(*mm, def, op, s, chi, tp);
    mm->evaluate(s, chi.head<4>(), mp);
    evaluatePosition(*mm, def, s, chi, pp);
    acc += tp.position.dp_dchi.sum() + tp.orientation.d_target.sum() + mp.dW_ds.sum() + pp.p.sum() +
           mm->position(s, chi.head<4>()).sum();
  }
  EXPECT_EQ(g.allocations(), 0);
  EXPECT_TRUE(std::isfinite(acc));
}

}  // namespace
}  // namespace ramo::traj
