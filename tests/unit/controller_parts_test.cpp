#include <gtest/gtest.h>

#include "ramo/core/controller/faults.hpp"
#include "ramo/core/controller/profile.hpp"
#include "ramo/core/controller/safe_stop.hpp"

namespace ramo {
namespace {

TEST(Trapezoid, ReachesOneWithinLimitsAndStops) {
  const TrapezoidParams p{0.2, 0.1};
  const double dt = 0.001;
  double s = 0.0, v = 0.0, t = 0.0;
  double v_seen = 0.0;
  while (s < 1.0 && t < 100.0) {
    const double vn = trapezoidVelocity(p, s, v, dt);
    ASSERT_LE(vn, p.v_max + 1e-15);
    ASSERT_LE(std::abs(vn - v), p.a_max * dt * (1.0 + 1e-9) + 1e-15) << "at s " << s;
    v = vn;
    v_seen = std::max(v_seen, v);
    s += v * dt;
    ASSERT_LE(s, 1.0 + 1e-12);
    t += dt;
  }
  EXPECT_NEAR(s, 1.0, 1e-9);
  EXPECT_NEAR(v_seen, p.v_max, 1e-12);
  // Trapezoid duration: 1/v_max + v_max/a_max = 7 s (plus the discrete final approach).
  EXPECT_NEAR(t, 7.0, 0.05);
  EXPECT_EQ(trapezoidVelocity(p, 1.0, v, dt), 0.0);
}

TEST(Trapezoid, RampsFromThePreviousValueAndKeepsItsDriveWhenHeld) {
  const TrapezoidParams p{0.2, 0.1};
  const double dt = 0.001;
  // From rest: one ramp step; a negative previous value restarts from zero, not below.
  EXPECT_NEAR(trapezoidVelocity(p, 0.5, 0.0, dt), p.a_max * dt, 1e-15);
  EXPECT_NEAR(trapezoidVelocity(p, 0.5, -0.05, dt), p.a_max * dt, 1e-15);
  // The profile is a function of s and its own value: while s is held the desired
  // velocity stays at v_max (the drive to progress is kept).
  double v = p.v_max;
  for (int k = 0; k < 1000; ++k) v = trapezoidVelocity(p, 0.3, v, dt);
  EXPECT_DOUBLE_EQ(v, p.v_max);
}

TEST(SafeStop, SynchronisedDecelerationWithinLimits) {
  using V = Eigen::Matrix<double, 6, 1>;
  V qd;
  qd << 1.0, -0.5, 0.2, 0.0, -2.0, 0.7;
  V a = V::Constant(4.0);
  a[4] = 2.0;
  const double dt = 0.001;
  V prev = qd;
  int steps = 0;
  while (prev.norm() > 0.0 && steps < 10000) {
    // No limit in reach (q = 0 inside +-100 rad): the plain synchronous ramp.
    const V next = safeStopVelocity<6>(V::Zero(), V::Constant(-100.0), V::Constant(100.0), a, dt, prev);
    for (int i = 0; i < 6; ++i) {
      ASSERT_LE(std::abs(next[i] - prev[i]), a[i] * dt * (1 + 1e-12));
      ASSERT_LE(std::abs(next[i]), std::abs(prev[i]));
      // Same direction in joint space: next is a non-negative multiple of prev.
      if (std::abs(qd[i]) > 0 && next.norm() > 0) {
        EXPECT_NEAR(next[i] / prev[i], next[0] / prev[0], 1e-12);
      }
    }
    prev = next;
    ++steps;
  }
  // Slowest joint: 2 rad/s at 2 rad/s^2 -> 1 s.
  EXPECT_NEAR(steps * dt, 1.0, 2 * dt);
}

TEST(SafeStop, NonFiniteVelocitiesAreZeroed) {
  using V = Eigen::Matrix<double, 2, 1>;
  V qd(std::nan(""), 1.0);
  const V out = safeStopVelocity<2>(V::Zero(), V::Constant(-1.0), V::Constant(1.0), V::Constant(1.0), 0.001, qd);
  EXPECT_EQ(out[0], 0.0);
  EXPECT_GT(out[1], 0.0);
}

TEST(StoppableBounds, JointDrivenAtItsBoundNeverCrossesTheLimit) {
  using V = Eigen::Matrix<double, 1, 1>;
  const V lower = V::Constant(-1.0), upper = V::Constant(1.0), vmax = V::Constant(2.0), amax = V::Constant(3.0);
  const double dt = 0.001;
  V q = V::Constant(0.0), lb, ub;
  double v = 0.0;
  for (int k = 0; k < 5000; ++k) {
    stoppableVelocityBounds<1>(q, lower, upper, vmax, amax, dt, lb, ub);
    const double vn = std::min(ub[0], v + amax[0] * dt);
    // The bound never asks for more braking than the acceleration limit gives (exact
    // discrete stopping speed), not even in the last cycles before the limit.
    // (Rounding: 1e-12 rad of q in one cycle.)
    ASSERT_GE(vn, v - amax[0] * dt - 1e-12 / dt) << "bound demands too hard a braking at k " << k;
    v = vn;
    q[0] += v * dt;
    ASSERT_LE(q[0], upper[0] + 1e-12);
  }
  EXPECT_NEAR(q[0], upper[0], 1e-3);
  // Beyond the limit: may only move back.
  q[0] = 1.1;
  stoppableVelocityBounds<1>(q, lower, upper, vmax, amax, dt, lb, ub);
  EXPECT_EQ(ub[0], 0.0);
  EXPECT_LT(lb[0], 0.0);
}

TEST(Faults, SetHasFallback) {
  FaultSet f;
  EXPECT_FALSE(f.any());
  f.set(Fault::kClearance);
  EXPECT_TRUE(f.has(Fault::kClearance));
  EXPECT_FALSE(f.fallback());
  f.set(Fault::kQpInfeasible);
  EXPECT_TRUE(f.fallback());
  EXPECT_STREQ(toString(Fault::kQpInfeasible), "QP infeasible");
}

}  // namespace
}  // namespace ramo
