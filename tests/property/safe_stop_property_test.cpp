// The controller's joint velocity bounds (safe_stop.hpp: stoppableSpeed,
// stoppableVelocityBounds, jointCommandBounds; QP row 8) against the integration the
// controller actually does: the command changes by at most a dt per cycle and the joint
// moves q += qd_cmd dt. Seeded random joints (limits, velocity and acceleration limits,
// cycle period), started anywhere inside their limits at a stoppable velocity, driven
// towards a limit as hard as the bounds allow (sometimes anywhere inside them, for
// arbitrary velocities): q never passes a limit by more than floating-point rounding
// (1e-12 rad, not a dt^2/8), the bounds never need "braking wins", a joint driven at its
// bound lands on the limit, and stoppableSpeed is the exact discrete stopping speed.
// The safe stop (safeStopVelocity) from seeded random multi-joint states within those
// bounds: every joint stays inside its limits, brakes by at most a dt per cycle and comes
// to rest; where no limit is in the way the stop is path-synchronous (the velocity ratios
// stay constant), and a joint that the common ramp would carry past its limit brakes
// harder while the others keep the ramp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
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

// ---- The safe stop (safeStopVelocity) -------------------------------------------------

constexpr int kN = 6;
using VN = Eigen::Matrix<double, kN, 1>;

struct Arm {
  VN lower, upper, v_max, a;
  double dt = 0.004;
};

Arm randomArm(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double dts[] = {0.001, 0.002, 0.004, 0.008, 0.0005 + 0.0095 * u(rng)};
  Arm arm;
  for (int i = 0; i < kN; ++i) {
    arm.lower[i] = -0.1 - 6.2 * u(rng);
    arm.upper[i] = 0.1 + 6.2 * u(rng);
    arm.v_max[i] = 0.1 + 3.9 * u(rng);
    arm.a[i] = 0.5 + 19.5 * u(rng);
  }
  arm.dt = dts[std::uniform_int_distribution<int>(0, 4)(rng)];
  return arm;
}

/// A state the controller can be in when the stop starts: the last command v was within
/// the stoppable bounds from q_prev (QP row 8), and q = q_prev + v dt. Each joint is, at
/// random, anywhere in its limits at any velocity inside its bounds, or close to a limit
/// (within a few cycles' braking distance) pressed against its bound towards it.
void randomState(const Arm& arm, std::mt19937_64& rng, VN& q, VN& v) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < kN; ++i) {
    const double kind = u(rng);
    const bool up = u(rng) < 0.5;
    double q_prev;
    if (kind < 0.4) {
      // Near a limit: room from a fraction of a cycle's a dt^2 to the braking distance from v_max.
      const double room = std::min(arm.upper[i] - arm.lower[i],
                                   arm.a[i] * arm.dt * arm.dt * std::pow(10.0, -1.0 + 5.0 * u(rng)));
      q_prev = up ? arm.upper[i] - room : arm.lower[i] + room;
    } else {
      q_prev = arm.lower[i] + (arm.upper[i] - arm.lower[i]) * u(rng);
    }
    V1 lb, ub;
    stoppableVelocityBounds<1>(V1::Constant(q_prev), V1::Constant(arm.lower[i]), V1::Constant(arm.upper[i]),
                               V1::Constant(arm.v_max[i]), V1::Constant(arm.a[i]), arm.dt, lb, ub);
    if (kind < 0.4) {
      v[i] = up ? ub[0] : lb[0];  // the worst case: at the bound, towards the limit
    } else if (kind < 0.5) {
      v[i] = 0.0;
    } else {
      v[i] = lb[0] + (ub[0] - lb[0]) * u(rng);
    }
    q[i] = q_prev + v[i] * arm.dt;
  }
}

struct StopResult {
  double worst_crossing = 0.0;   // rad beyond a limit (0: never)
  double worst_dv_excess = 0.0;  // largest |v_{k+1} - v_k| - a dt, rad/s (rounding only)
  bool reversed = false;         // a joint's velocity changed sign
  bool rest = false;             // every joint at exactly 0 at the end
  int cycles = 0;
  double worst_ratio_error = 0.0;  // largest |v_i(k)/v_i(0) - v_j(k)/v_j(0)| (synchrony)
  int capped_cycles = 0;           // cycles in which some joint left the common ramp
};

/// The safe stop from (q, v) until rest, integrated as the controller does (q += v dt).
StopResult runStop(const Arm& arm, VN q, VN v) {
  StopResult r;
  const VN v0 = v;
  double t_stop = 0.0;
  for (int i = 0; i < kN; ++i) t_stop = std::max(t_stop, std::abs(v[i]) / arm.a[i]);
  const int max_cycles = static_cast<int>(std::ceil(t_stop / arm.dt)) + 2;
  for (; r.cycles < max_cycles && (v.array() != 0.0).any(); ++r.cycles) {
    const VN next = safeStopVelocity<kN>(q, arm.lower, arm.upper, arm.a, arm.dt, v);
    // The plain synchronous ramp, for the record: which cycles left it.
    double ts = 0.0;
    for (int i = 0; i < kN; ++i) ts = std::max(ts, std::abs(v[i]) / arm.a[i]);
    const VN ramp = ts <= arm.dt ? VN::Zero() : VN(v * (1.0 - arm.dt / ts));
    if (next != ramp) ++r.capped_cycles;
    for (int i = 0; i < kN; ++i) {
      r.worst_dv_excess = std::max(r.worst_dv_excess, std::abs(next[i] - v[i]) - arm.a[i] * arm.dt);
      if (next[i] * v[i] < 0.0) r.reversed = true;
    }
    v = next;
    q += v * arm.dt;
    for (int i = 0; i < kN; ++i) r.worst_crossing = std::max({r.worst_crossing, q[i] - arm.upper[i], arm.lower[i] - q[i]});
    // Synchrony: every moving joint at the same fraction of its starting velocity.
    double f_ref = std::numeric_limits<double>::quiet_NaN();
    for (int i = 0; i < kN; ++i) {
      if (v0[i] == 0.0) continue;
      const double f = v[i] / v0[i];
      if (std::isnan(f_ref)) f_ref = f;
      r.worst_ratio_error = std::max(r.worst_ratio_error, std::abs(f - f_ref));
    }
  }
  r.rest = (v.array() == 0.0).all();
  return r;
}

/// Whether the plain synchronous ramp from (q, v) keeps every joint at least `margin`
/// inside its limits (a reference computation, independent of safeStopVelocity).
bool rampFits(const Arm& arm, VN q, VN v, double margin) {
  for (int k = 0; k < 100000 && (v.array() != 0.0).any(); ++k) {
    double ts = 0.0;
    for (int i = 0; i < kN; ++i) ts = std::max(ts, std::abs(v[i]) / arm.a[i]);
    v = ts <= arm.dt ? VN::Zero() : VN(v * (1.0 - arm.dt / ts));
    q += v * arm.dt;
    for (int i = 0; i < kN; ++i) {
      if (q[i] > arm.upper[i] - margin || q[i] < arm.lower[i] + margin) return false;
    }
  }
  return true;
}

TEST(SafeStop, EveryJointStaysInsideItsLimitsAndComesToRestWithinTheAccelerationLimit) {
  std::mt19937_64 rng(20261214);
  constexpr int kTrials = 20000;
  double worst = 0.0, worst_dv = -1.0;
  int failed = 0, capped_trials = 0, not_at_rest = 0, reversed = 0;
  for (int t = 0; t < kTrials; ++t) {
    const Arm arm = randomArm(rng);
    VN q, v;
    randomState(arm, rng, q, v);
    const StopResult r = runStop(arm, q, v);
    worst = std::max(worst, r.worst_crossing);
    worst_dv = std::max(worst_dv, r.worst_dv_excess);
    if (r.capped_cycles > 0) ++capped_trials;
    if (!r.rest) ++not_at_rest;
    if (r.reversed) ++reversed;
    if (r.worst_crossing > kRound && ++failed <= 5) {
      ADD_FAILURE() << "trial " << t << ": a joint " << r.worst_crossing << " rad beyond its limit (dt " << arm.dt
                    << " s, v0 " << v.transpose() << ")";
    }
  }
  std::printf("%d stops: largest crossing %.3g rad, %d failed, largest |dv| - a dt %.3g rad/s, %d left the ramp\n",
              kTrials, worst, failed, worst_dv, capped_trials);
  EXPECT_EQ(failed, 0);
  // Rounding of v - a dt at |v| <= 4 rad/s: a few 1e-16 rad/s.
  EXPECT_LE(worst_dv, 1e-14) << "a joint braked harder than a dt";
  EXPECT_EQ(not_at_rest, 0) << "not at rest after the slowest joint's stopping time";
  EXPECT_EQ(reversed, 0);
  // The trials exercise the limit-aware part, not only the plain ramp.
  EXPECT_GT(capped_trials, kTrials / 10);
}

TEST(SafeStop, PathSynchronousWhenNoLimitIsInTheWay) {
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  constexpr int kTrials = 5000;
  int checked = 0;
  double worst = 0.0;
  for (int t = 0; t < kTrials; ++t) {
    const Arm arm = randomArm(rng);
    VN q, v;
    // Anywhere inside the limits at a velocity inside the bounds (no joint pressed to a limit).
    for (int i = 0; i < kN; ++i) {
      const double qp = arm.lower[i] + (arm.upper[i] - arm.lower[i]) * u(rng);
      V1 lb, ub;
      stoppableVelocityBounds<1>(V1::Constant(qp), V1::Constant(arm.lower[i]), V1::Constant(arm.upper[i]),
                                 V1::Constant(arm.v_max[i]), V1::Constant(arm.a[i]), arm.dt, lb, ub);
      v[i] = lb[0] + (ub[0] - lb[0]) * u(rng);
      q[i] = qp + v[i] * arm.dt;
    }
    if (!rampFits(arm, q, v, 1e-9)) continue;
    ++checked;
    const StopResult r = runStop(arm, q, v);
    ASSERT_TRUE(r.rest) << "trial " << t;
    ASSERT_LE(r.worst_crossing, 0.0) << "trial " << t;
    EXPECT_EQ(r.capped_cycles, 0) << "trial " << t << ": left the synchronous ramp with no limit in the way";
    worst = std::max(worst, r.worst_ratio_error);
  }
  std::printf("%d of %d stops with no limit in the way: largest velocity-ratio error %.3g\n", checked, kTrials, worst);
  EXPECT_GT(checked, kTrials / 2);
  EXPECT_LE(worst, 1e-12) << "the joints did not stay synchronous";
}

TEST(SafeStop, AJointAtItsBoundNearItsLimitBrakesHarderTheOthersKeepTheRamp) {
  // docs/controller.md's example: a = 6 rad/s^2, dt = 4 ms; joint 0 is 0.05 rad from its
  // upper limit at its stoppable bound (0.7626 rad/s), joint 1 runs at 1.5 rad/s (far from
  // its limits), joint 2 at -0.5 rad/s. The plain ramp (0.25 s) would carry joint 0
  // 0.094 rad, 0.044 rad beyond its limit.
  Arm arm;
  arm.lower = VN::Constant(-3.0);
  arm.upper = VN::Constant(3.0);
  arm.v_max = VN::Constant(2.0);
  arm.a = VN::Constant(6.0);
  arm.dt = 0.004;
  arm.upper[0] = 0.05;
  VN q = VN::Zero(), v = VN::Zero();
  v[0] = stoppableSpeed(0.05, 6.0, 0.004);
  v[1] = 1.5;
  v[2] = -0.5;
  EXPECT_NEAR(v[0], 0.7626, 1e-4);
  int k = 0, stop0 = -1;
  double worst_ratio = 0.0;
  for (; k < 100 && (v.array() != 0.0).any(); ++k) {
    const VN next = safeStopVelocity<kN>(q, arm.lower, arm.upper, arm.a, arm.dt, v);
    for (int i = 0; i < kN; ++i) ASSERT_LE(std::abs(next[i] - v[i]), 6.0 * 0.004 * (1.0 + 1e-12)) << i << " at " << k;
    if (v[2] != 0.0) worst_ratio = std::max(worst_ratio, std::abs(next[1] / next[2] - v[1] / v[2]));
    v = next;
    q += v * arm.dt;
    ASSERT_LE(q[0], 0.05 + kRound) << "joint 0 passed its limit at cycle " << k;
    if (stop0 < 0 && v[0] == 0.0) stop0 = k;
  }
  // Joints 1 and 2 keep the common ramp and their ratio (-3): they stop together after
  // 1.5 / 6 = 0.25 s = 62.5 cycles; joint 0 rests on its limit earlier.
  EXPECT_LE(worst_ratio, 1e-12);
  EXPECT_EQ(k, 63);
  EXPECT_GE(stop0, 0);
  EXPECT_LT(stop0, k - 1);
  EXPECT_NEAR(q[0], 0.05, 1e-9) << "at rest on the limit (no margin given away)";
  EXPECT_NEAR(q[1], 1.5 * 1.5 / (2.0 * 6.0), 0.01);
}

TEST(SafeStop, TooFastForItsRoomBrakesAtTheAccelerationLimit) {
  // Only a command from outside the stoppable bounds gets here: a joint beyond its limit,
  // or too fast for its room. It brakes by exactly a dt per cycle, no more.
  using V2 = Eigen::Matrix<double, 2, 1>;
  const V2 lower = V2::Constant(-1.0), upper = V2::Constant(1.0), a = V2::Constant(3.0);
  const double dt = 0.001;
  V2 q(1.0, 0.0), v(1.0, 2.0);  // joint 0 on its limit at 1 rad/s, joint 1 sets a slower ramp
  const V2 next = safeStopVelocity<2>(q, lower, upper, a, dt, v);
  EXPECT_NEAR(next[0], 1.0 - 3.0 * dt, 1e-15);
  EXPECT_EQ(next[1], 2.0 * (1.0 - dt / (2.0 / 3.0)));
  q << 1.2, -1.5;  // beyond both limits, moving further out
  v << 0.5, -0.5;
  const V2 out = safeStopVelocity<2>(q, lower, upper, a, dt, v);
  EXPECT_NEAR(out[0], 0.5 - 3.0 * dt, 1e-15);
  EXPECT_NEAR(out[1], -0.5 + 3.0 * dt, 1e-15);
  // Moving back from beyond a limit is not braked harder than the ramp.
  v << -0.5, 0.25;
  const V2 back = safeStopVelocity<2>(q, lower, upper, a, dt, v);
  EXPECT_EQ(back[0], -0.5 * (1.0 - dt / (0.5 / 3.0)));
  EXPECT_EQ(back[1], 0.25 * (1.0 - dt / (0.5 / 3.0)));
  // A non-finite position: that joint brakes at its limit, the other keeps the ramp.
  q << std::nan(""), 0.0;
  v << 0.5, 0.25;
  const V2 nanq = safeStopVelocity<2>(q, lower, upper, a, dt, v);
  EXPECT_NEAR(nanq[0], 0.5 - 3.0 * dt, 1e-15);
  EXPECT_EQ(nanq[1], 0.25 * (1.0 - dt / (0.5 / 3.0)));
}

}  // namespace
}  // namespace ramo
