// The controller's joint velocity bounds (safe_stop.hpp: stoppableSpeed,
// stoppableVelocityBounds, jointCommandBounds; QP row 8) against the integration the
// controller actually does: the command changes by at most a dt per cycle and the joint
// moves q += qd_cmd dt. Seeded random joints (limits, velocity and acceleration limits,
// cycle period), started anywhere inside their limits at a stoppable velocity, driven
// towards a limit as hard as the bounds allow (sometimes anywhere inside them, for
// arbitrary velocities): q never passes a limit by more than floating-point rounding
// (1e-12 rad, not a dt^2/8), the bounds never need "braking wins", a joint driven at its
// bound lands on the limit, and stoppableSpeed is the exact discrete stopping speed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "ramo/core/controller/safe_stop.hpp"

namespace ramo {
namespace {

using V1 = Eigen::Matrix<double, 1, 1>;
constexpr double kRound = 1e-12;  // rad: floating-point rounding, nothing more

/// Distance the controller's integration covers from command v (>= 0) braking at a dt per
/// cycle to standstill: v dt + (v - a dt) dt + ... while positive.
double discreteStoppingDistance(double v, double a, double dt) {
  double d = 0.0;
  for (; v > 0.0; v -= a * dt) d += v * dt;
  return d;
}

struct Joint {
  double lower, upper, v_max, a, dt;
};

Joint randomJoint(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double dts[] = {0.001, 0.002, 0.004, 0.008, 0.0005 + 0.0095 * u(rng)};
  Joint j;
  j.lower = -0.1 - 6.2 * u(rng);
  j.upper = 0.1 + 6.2 * u(rng);
  j.v_max = 0.1 + 3.9 * u(rng);
  j.a = 0.5 + 19.5 * u(rng);
  j.dt = dts[std::uniform_int_distribution<int>(0, 4)(rng)];
  return j;
}

TEST(StoppableSpeed, IsTheExactDiscreteStoppingSpeed) {
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int t = 0; t < 20000; ++t) {
    const double a = 0.5 + 19.5 * u(rng);
    const double dt = 0.0005 + 0.0095 * u(rng);
    // Rooms from a fraction of one cycle's a dt^2 to many cycles of braking.
    const double room = a * dt * dt * std::pow(10.0, -2.0 + 6.0 * u(rng));
    const double v = stoppableSpeed(room, a, dt);
    ASSERT_GT(v, 0.0);
    ASSERT_LE(discreteStoppingDistance(v, a, dt), room * (1.0 + 1e-12)) << "room " << room << " a " << a << " dt " << dt;
    // ... and the largest such speed: a little faster no longer stops in time.
    ASSERT_GT(discreteStoppingDistance(v * (1.0 + 1e-9), a, dt), room) << "room " << room << " a " << a << " dt " << dt;
  }
  EXPECT_EQ(stoppableSpeed(0.0, 6.0, 0.004), 0.0);
  EXPECT_EQ(stoppableSpeed(-1e-3, 6.0, 0.004), 0.0);
  EXPECT_EQ(stoppableSpeed(std::nan(""), 6.0, 0.004), 0.0);
  // Multiples of a dt and the one-cycle room cap, exactly.
  EXPECT_NEAR(stoppableSpeed(6.0 * 0.004 * 0.004 * 0.5, 6.0, 0.004), 0.5 * 6.0 * 0.004, 1e-15);
  EXPECT_NEAR(stoppableSpeed(6.0 * 0.004 * 0.004 * 6.0, 6.0, 0.004), 3.0 * 6.0 * 0.004, 1e-15);
  EXPECT_NEAR(stoppableSpeed(6.0 * 0.004 * 0.004 * 10.0, 6.0, 0.004), 4.0 * 6.0 * 0.004, 1e-15);
}

struct RunResult {
  double worst_crossing = 0.0;  // rad, largest distance beyond a limit (0: never)
  int braking_wins = 0;         // cycles in which the bounds disagreed
  double q = 0.0, v = 0.0;      // final state
};

/// Drives one joint for `cycles` with the controller's integration, towards the upper
/// (up) or lower limit, at the bound or (with probability p_random) anywhere inside.
RunResult drive(const Joint& jt, double q0, double v0, bool up, double p_random, int cycles, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const V1 lower = V1::Constant(jt.lower), upper = V1::Constant(jt.upper), vmax = V1::Constant(jt.v_max),
           amax = V1::Constant(jt.a);
  V1 q = V1::Constant(q0), v = V1::Constant(v0), lo, hi, lb, ub;
  RunResult r;
  for (int k = 0; k < cycles; ++k) {
    stoppableVelocityBounds<1>(q, lower, upper, vmax, amax, jt.dt, lb, ub);
    const double dv = jt.a * jt.dt;
    // Velocity rounding: what moves q by kRound in one cycle.
    if (ub[0] < v[0] - dv - kRound / jt.dt || lb[0] > v[0] + dv + kRound / jt.dt) ++r.braking_wins;
    jointCommandBounds<1>(q, lower, upper, vmax, amax, jt.dt, v, lo, hi);
    EXPECT_LE(lo[0], hi[0]);
    // The QP may pick anything inside [lo, hi]; pressing the bound is the worst case.
    double cmd = up ? hi[0] : lo[0];
    if (u(rng) < p_random) cmd = lo[0] + (hi[0] - lo[0]) * u(rng);
    EXPECT_LE(std::abs(cmd - v[0]), dv * (1.0 + 1e-12) + 1e-15) << "the command jumps at cycle " << k;
    v[0] = cmd;
    q[0] += v[0] * jt.dt;
    r.worst_crossing = std::max({r.worst_crossing, q[0] - jt.upper, jt.lower - q[0]});
  }
  r.q = q[0];
  r.v = v[0];
  return r;
}

TEST(JointCommandBounds, JointDrivenTowardsEitherLimitNeverCrossesIt) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr int kTrials = 3000, kCycles = 800;
  double worst = 0.0;
  int wins = 0, failed = 0;
  for (int t = 0; t < kTrials; ++t) {
    const Joint jt = randomJoint(rng);
    const bool up = (t % 2) == 0;
    // Start within reach of the limit in kCycles (at most half of them at v_max), at a
    // velocity the bounds allow there (random, towards or away from the limit).
    const double reach = std::min(jt.upper - jt.lower, 0.5 * kCycles * jt.dt * jt.v_max);
    const double q0 = up ? jt.upper - reach * u(rng) : jt.lower + reach * u(rng);
    V1 lb, ub;
    stoppableVelocityBounds<1>(V1::Constant(q0), V1::Constant(jt.lower), V1::Constant(jt.upper),
                               V1::Constant(jt.v_max), V1::Constant(jt.a), jt.dt, lb, ub);
    const double v0 = (t % 7 == 0) ? 0.0 : lb[0] + (ub[0] - lb[0]) * u(rng);
    const double p_random = (t % 3 == 0) ? 0.0 : 0.2;
    const RunResult r = drive(jt, q0, v0, up, p_random, kCycles, rng);
    worst = std::max(worst, r.worst_crossing);
    wins += r.braking_wins;
    if (r.worst_crossing > kRound) {
      if (++failed <= 5) {
        ADD_FAILURE() << "trial " << t << ": q " << r.worst_crossing << " rad beyond its " << (up ? "upper" : "lower")
                      << " limit (a " << jt.a << " rad/s^2, dt " << jt.dt << " s, a dt^2/8 "
                      << jt.a * jt.dt * jt.dt / 8.0 << ", q0 " << q0 << ", v0 " << v0 << ")";
      }
    }
  }
  std::printf("%d trials: largest crossing %.3g rad, %d failed, %d braking-wins cycles\n", kTrials, worst, failed, wins);
  EXPECT_EQ(failed, 0);
  EXPECT_EQ(wins, 0) << "the stoppable bound asked for more braking than a_max dt";
}

TEST(JointCommandBounds, JointDrivenAtItsBoundComesToRestOnTheLimit) {
  // No margin is given away: pressed against its bound, a joint stops on the limit itself.
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int t = 0; t < 500; ++t) {
    const Joint jt = randomJoint(rng);
    const bool up = (t % 2) == 0;
    const double reach = std::min(jt.upper - jt.lower, 500 * jt.dt * jt.v_max * u(rng));
    const double q0 = up ? jt.upper - reach : jt.lower + reach;
    // Enough cycles to speed up, cross the reach at v_max and brake again.
    const int cycles = static_cast<int>(std::ceil(reach / (jt.v_max * jt.dt) + 2.0 * jt.v_max / (jt.a * jt.dt))) + 10;
    const RunResult r = drive(jt, q0, 0.0, up, 0.0, cycles, rng);
    ASSERT_LE(r.worst_crossing, kRound) << "trial " << t;
    EXPECT_NEAR(r.q, up ? jt.upper : jt.lower, kRound) << "trial " << t;
    EXPECT_NEAR(r.v, 0.0, kRound / jt.dt) << "trial " << t;
  }
}

TEST(JointCommandBounds, BeyondALimitOnlyBackAndTooFastBrakesAtTheLimit) {
  const V1 lower = V1::Constant(-1.0), upper = V1::Constant(1.0), vmax = V1::Constant(2.0), amax = V1::Constant(3.0);
  const double dt = 0.001;
  V1 lo, hi;
  jointCommandBounds<1>(V1::Constant(1.1), lower, upper, vmax, amax, dt, V1::Constant(0.0), lo, hi);
  EXPECT_EQ(hi[0], 0.0);
  EXPECT_NEAR(lo[0], -amax[0] * dt, 1e-15);
  // At the limit at 1 rad/s (impossible to stop in time): brake by a dt, no more.
  jointCommandBounds<1>(V1::Constant(1.0), lower, upper, vmax, amax, dt, V1::Constant(1.0), lo, hi);
  EXPECT_EQ(lo[0], hi[0]);
  EXPECT_NEAR(hi[0], 1.0 - amax[0] * dt, 1e-15);
  jointCommandBounds<1>(V1::Constant(-1.0), lower, upper, vmax, amax, dt, V1::Constant(-1.0), lo, hi);
  EXPECT_EQ(lo[0], hi[0]);
  EXPECT_NEAR(lo[0], -1.0 + amax[0] * dt, 1e-15);
}

}  // namespace
}  // namespace ramo
