// The firmware application against simulated CiA 402 drives on VirtualBuses, on a
// simulated clock: start-up, enable, approach, and every fault path to safe stop.
#include <gtest/gtest.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <limits>
#include <vector>

#include "firmware_rig.hpp"
#include "ramo/config/arm_capsules.hpp"
#include "reduced_work.hpp"
#include "ramo/core/controller/safe_stop.hpp"
#include "ramo/firmware/replay.hpp"
#include "ramo/firmware/signals.hpp"

namespace ramo {
namespace {

using firmware::SupervisorState;
namespace fw_fault = firmware::fw_fault;
constexpr double kTol = 1e-6;  // relative, floating-point slack on the limits
// rad: how far a position target may be beyond its joint limit. The controller's joint
// bounds (row 8) start from the measured position, the target quantised to encoder
// counts (2 pi / 2^20 = 6e-6 rad): half a count, with rounding.
constexpr double kLimitTol = 4e-6;

TEST(Firmware, IkPutsTheCupAboveTheLearnedStartPointingDown) {
  test::FirmwareRig rig;
  ChainData<6> d;
  forwardKinematics(rig.app->task().chain, d, rig.q0);
  EXPECT_LT((d.tool.p - Vec3(0.21, -0.21, 0.56)).norm(), 1e-6);
  EXPECT_LT((d.tool.R.col(2) - Vec3(0.0, 0.0, -1.0)).norm(), 1e-6);
}

// The shipped task names the arm's surface model: the self-filter removes the robot by its 8
// capsules and the tool hull, not by the link hull's 33 spheres (self_filter.hpp), and a task
// without the key keeps the link hull (and filter_only) as before.
TEST(Firmware, TheSelfFilterUsesTheArmsSurfaceModelWhereTheTaskNamesIt) {
  test::FirmwareRig rig;
  const auto& task = rig.app->task();
  ASSERT_FALSE(task.description.self_filter.robot_model.empty());
  const auto capsules = config::loadArmCapsules(task.description.self_filter.robot_model, task.chain.description);
  ASSERT_NE(rig.app->selfFilter(), nullptr);
  EXPECT_EQ(rig.app->selfFilter()->partCount(), static_cast<int>(capsules.size()) + task.config.tool_hull.count);
  test::FirmwareRig by_hull({}, nullptr, [](config::Task<SuctionDims>& t) { t.description.self_filter.robot_model.clear(); });
  const auto& th = by_hull.app->task();
  EXPECT_EQ(by_hull.app->selfFilter()->partCount(), static_cast<int>(th.config.link_hull.size() + th.description.filter_spheres.size()) +
                                                        th.config.tool_hull.count);
}

TEST(Firmware, EnablesEveryDriveReachesApproachAndCommandsMotion) {
  test::FirmwareRig rig;
  EXPECT_EQ(rig.app->state(), SupervisorState::kBoot);
  const int to_ready = rig.stepUntilState(SupervisorState::kReady, 3000);
  ASSERT_LT(to_ready, 3000) << firmware::toString(rig.app->state());
  for (int j = 0; j < 6; ++j) EXPECT_TRUE(rig.app->drive(j).status().operational()) << j;
  EXPECT_GT(rig.app->cyclesIn(SupervisorState::kConfigure), 0u);
  EXPECT_GT(rig.app->cyclesIn(SupervisorState::kEnable), 0u);
  // Enabling never jumps: the first target is where the drive stands.
  for (int j = 0; j < 6; ++j) EXPECT_NEAR(rig.app->targets()[j], rig.q0[j], 1e-5) << j;
  ASSERT_LT(rig.stepUntilState(SupervisorState::kApproach, 10), 10);
  for (int k = 0; k < 1500; ++k) rig.step();
  EXPECT_EQ(rig.app->state(), SupervisorState::kApproach);
  EXPECT_EQ(rig.app->faults(), 0u);
  double moved = 0.0;
  for (int j = 0; j < 6; ++j) moved += std::abs(rig.plant->positionRad(rig.names[static_cast<std::size_t>(j)]) - rig.q0[j]);
  EXPECT_GT(moved, 1e-2);
  EXPECT_GT(rig.app->controllerOutputs().chi[0], 0.0);  // s advances
  EXPECT_LE(rig.worst_v_ratio, 1.0 + kTol);
  EXPECT_LE(rig.worst_a_ratio, 1.0 + kTol);
  // The drives follow the targets (to the count).
  for (int j = 0; j < 6; ++j) {
    EXPECT_NEAR(rig.plant->positionRad(rig.names[static_cast<std::size_t>(j)]), rig.app->targets()[j], 1e-4) << j;
  }
  const firmware::CycleStats& st = rig.app->stats();
  EXPECT_EQ(st.cycles, rig.app->cycles());
  EXPECT_EQ(st.worst_lateness_ns, 0);
  EXPECT_EQ(st.compute.count(), st.cycles);
}

TEST(Firmware, ReachesTheGoalAndIsDone) {
  test::FirmwareRig rig;
  ASSERT_LT(rig.stepUntilState(SupervisorState::kApproach, 3000), 3000);
  const int n = rig.stepUntil([&] { return rig.app->state() != SupervisorState::kApproach; }, 20000);
  EXPECT_LT(n, 20000);
  EXPECT_GT(n, 5000);  // v_max of s is 0.15/s: at least 6.7 s
  std::printf("approach: %d cycles, compute mean %.1f us, median <= %.0f us, p99 <= %.0f us, max %.1f us\n", n,
              rig.app->stats().compute.meanNs() * 1e-3,
              static_cast<double>(rig.app->stats().compute.quantileNs(0.5)) * 1e-3,
              static_cast<double>(rig.app->stats().compute.quantileNs(0.99)) * 1e-3,
              static_cast<double>(rig.app->stats().compute.maxNs()) * 1e-3);
  EXPECT_EQ(rig.app->state(), SupervisorState::kDone) << firmware::toString(rig.app->state());
  EXPECT_EQ(rig.app->faults(), 0u);
  EXPECT_LE(rig.worst_v_ratio, 1.0 + kTol);
  EXPECT_LE(rig.worst_a_ratio, 1.0 + kTol);
}

enum class Inject { kDriveFault, kEmcy, kHeartbeat, kBusOff, kStalePerception, kQpFallback, kWatchdog, kSignal };

struct FaultCase {
  Inject inject;
  std::uint32_t expected;
  const char* name;
};

class FirmwareFault : public ::testing::TestWithParam<FaultCase> {};

TEST_P(FirmwareFault, EndsInSafeStopWithinTheLimits) {
  const FaultCase c = GetParam();
  std::atomic<bool> stop{false};
  firmware::FirmwareOptions o;
  o.stop_flag = &stop;
  if (c.inject == Inject::kStalePerception) {
    o.perception_max_age_s = 0.05;
    o.hold_timeout_s = 0.2;
  }
  test::FirmwareRig rig(o);
  const bool live = c.inject == Inject::kStalePerception;
  auto stepLive = [&] {
    if (live) rig.publishPerception();
    rig.step();
  };
  for (int k = 0; k < 3000 && rig.app->state() != SupervisorState::kApproach; ++k) stepLive();
  ASSERT_EQ(rig.app->state(), SupervisorState::kApproach);
  for (int k = 0; k < 800; ++k) stepLive();
  ASSERT_EQ(rig.app->state(), SupervisorState::kApproach);
  ASSERT_GT(rig.app->targetVelocity().norm(), 1e-3) << "must be moving when the fault comes";
  switch (c.inject) {
    case Inject::kDriveFault: rig.plant->drive("elbow_joint").setFollowingError(true); break;
    case Inject::kEmcy: rig.plant->injectFault("wrist_1_joint", 0x2310); break;
    case Inject::kHeartbeat: rig.plant->drive("shoulder_lift_joint").setSilent(true); break;
    case Inject::kBusOff: rig.plant->firmwareBus(1).forceState(hal::BusState::kBusOff); break;
    case Inject::kStalePerception: break;  // publishing stops
    case Inject::kQpFallback: {  // a non-finite object pose: the controller's fallback command
      Pose bad = rig.object;
      bad.p.x() = std::numeric_limits<double>::quiet_NaN();
      rig.app->perception().publishObject(bad, rig.clock.nowNs());
      break;
    }
    case Inject::kWatchdog: rig.clock.injectLateness(10000000); break;
    case Inject::kSignal: stop = true; break;
  }
  bool held = false;
  const int n = rig.stepUntil(
      [&] {
        held = held || rig.app->state() == SupervisorState::kHold;
        return rig.app->state() == SupervisorState::kStopped;
      },
      5000);
  EXPECT_LT(n, 5000);
  EXPECT_EQ(rig.app->state(), SupervisorState::kStopped);
  EXPECT_NE(rig.app->faults() & c.expected, 0u) << "faults " << rig.app->faults();
  if (!live) {  // a stale hold already stands still: safe stop then lasts no cycle
    EXPECT_GT(rig.app->cyclesIn(SupervisorState::kSafeStop), 1u);
  }
  EXPECT_GT(rig.app->cyclesIn(SupervisorState::kQuickStop), 0u);
  EXPECT_LE(rig.worst_v_ratio, 1.0 + kTol);
  EXPECT_LE(rig.worst_a_ratio, 1.0 + kTol);
  EXPECT_EQ(rig.app->targetVelocity().norm(), 0.0);
  EXPECT_LE(rig.worst_limit_excess, kLimitTol) << "a target beyond its joint limit";
  if (c.inject == Inject::kStalePerception) {
    EXPECT_TRUE(held);
  }
  if (c.inject == Inject::kWatchdog) {
    EXPECT_EQ(rig.app->stats().worst_lateness_ns, 10000000);
    EXPECT_GE(rig.app->stats().overruns, 1u);
    EXPECT_EQ(rig.app->stats().skipped_deadlines, 9u);
  }
  // The drives that still talk are disabled at the end.
  for (int j = 0; j < 6; ++j) {
    const hal::Cia402Drive& d = rig.app->drive(j);
    EXPECT_FALSE(d.status().operational() && d.status().faults == 0u) << j;
  }
}

INSTANTIATE_TEST_SUITE_P(Paths, FirmwareFault,
                         ::testing::Values(FaultCase{Inject::kDriveFault, fw_fault::kDriveFault, "drive_fault"},
                                           FaultCase{Inject::kEmcy, fw_fault::kEmcy, "emcy"},
                                           FaultCase{Inject::kHeartbeat, fw_fault::kHeartbeat, "heartbeat"},
                                           FaultCase{Inject::kBusOff, fw_fault::kBusOff, "bus_off"},
                                           FaultCase{Inject::kStalePerception, fw_fault::kPerceptionStale, "stale_perception"},
                                           FaultCase{Inject::kQpFallback, fw_fault::kQpFallback, "qp_fallback"},
                                           FaultCase{Inject::kWatchdog, fw_fault::kWatchdog, "watchdog"},
                                           FaultCase{Inject::kSignal, fw_fault::kSignal, "sigterm"}),
                         [](const ::testing::TestParamInfo<FaultCase>& i) { return std::string(i.param.name); });

// The fault stop near a joint limit. The elbow (joint 2) turns slowly downwards at the
// start of the approach (~0.05 rad/s) while the shoulder pan and the wrist (joints 0, 5)
// turn at ~0.45 rad/s; here its lower limit is 0.05 rad below the start, so it nears that
// limit (the controller would brake it onto it, QP row 8). A drive fault (on the wrist 2
// drive) comes in the first cycle in which the synchronous ramp, set by the fast joints,
// would carry the elbow more than 1 mrad past its limit (measured: 2.4 mrad above it at
// 0.06 rad/s, the ramp 0.115 s long moves it 3.4 mrad); the limit-aware stop
// (safeStopVelocity) brakes the elbow harder, within its acceleration limit, and every
// target stays inside its limits (measured: the elbow rests on its limit, 2e-16 rad).
TEST(FirmwareFault, DriveFaultWhileAJointBrakesOntoItsLimitStopsInsideTheLimits) {
  constexpr int kJ = 2;
  constexpr double kLower = 1.9765;  // rad: q0[2] = 2.0265 (the rig's IK start) - 0.05
  // The joint-limit damper off (limit_zone 0): it would hold the elbow 0.1 rad off the limit,
  // and this test is about the stop beneath it.
  test::FirmwareRig rig({}, nullptr, [&](config::Task<SuctionDims>& t) {
    t.chain.lower[kJ] = kLower;
    t.config.gains.limit_zone = 0.0;
  });
  ASSERT_NEAR(rig.q0[kJ] - 0.05, kLower, 0.002) << "the rig's start moved: place the limit again";
  ASSERT_LT(rig.stepUntilState(SupervisorState::kApproach, 3000), 3000);
  const double a = rig.app->accelerationLimit()[kJ], dt = rig.app->period();
  // The plain synchronous ramp (the slowest joint's stopping time T) moves the elbow
  // v (T - dt) / 2 further.
  auto rampTravel = [&] {
    double t_stop = 0.0;
    for (int j = 0; j < 6; ++j) t_stop = std::max(t_stop, std::abs(rig.app->targetVelocity()[j]) / rig.app->accelerationLimit()[j]);
    return -0.5 * rig.app->targetVelocity()[kJ] * (t_stop - dt);
  };
  const int n = rig.stepUntil([&] { return rampTravel() > rig.app->targets()[kJ] - kLower + 1e-3; }, 3000);
  ASSERT_LT(n, 3000) << "the synchronous ramp never would have passed the limit: no test";
  ASSERT_EQ(rig.app->state(), SupervisorState::kApproach);
  const double room = rig.app->targets()[kJ] - kLower;
  const double v = rig.app->targetVelocity()[kJ];
  std::printf("fault at approach cycle %d: elbow %.5f rad above its limit at %.4f rad/s (its bound %.4f); "
              "the synchronous ramp would move it %.5f rad\n",
              n, room, v, -stoppableSpeed(room - v * dt, a, dt), rampTravel());
  // Within the stoppable bound from the previous target (row 8), so the stop can keep it inside.
  EXPECT_GE(v, -stoppableSpeed(room - v * dt, a, dt) - 1e-12);
  EXPECT_LE(rig.worst_limit_excess, kLimitTol) << "beyond a limit before the fault";

  rig.plant->drive("wrist_2_joint").setFollowingError(true);
  double closest = room;
  const int m = rig.stepUntil(
      [&] {
        closest = std::min(closest, rig.app->targets()[kJ] - kLower);
        return rig.app->state() == SupervisorState::kStopped;
      },
      5000);
  ASSERT_LT(m, 5000);
  std::printf("stopped after %d cycles; elbow closest to its limit: %.3g rad, largest target beyond a limit %.3g rad\n",
              m, closest, rig.worst_limit_excess);
  EXPECT_NE(rig.app->faults() & fw_fault::kDriveFault, 0u);
  EXPECT_GT(rig.app->cyclesIn(SupervisorState::kSafeStop), 1u);
  EXPECT_LE(rig.worst_limit_excess, kLimitTol) << "the fault stop passed a joint limit";
  EXPECT_LE(rig.worst_v_ratio, 1.0 + kTol);
  EXPECT_LE(rig.worst_a_ratio, 1.0 + kTol);
  EXPECT_EQ(rig.app->targetVelocity().norm(), 0.0);
}

// Issue 19: with the elbow's upper limit tightened to 2.06 rad (the rig starts it at
// 2.0265) a plain approach commanded a target past it (2.060394 rad, 66 counts, in ramo
// sim). The controller's row 8 keeps the *measured* position stoppable, and with a drive
// that lags its target (plant drive_lag) the target runs ahead of it by v * lag. The
// firmware's rate limiter therefore also bounds each target by its own stoppable speed
// (stoppableVelocityBounds on target_, the position the drives are sent).
/// One run of the elbow-limit case: the plant's drive lag, a drive fault (wrist_2 following
/// error) injected at `fault_cycle` (-1: none); returns the highest elbow target and the
/// cycle it was first within 5 mrad of the limit (-1: never).
struct ElbowRun {
  double highest = -1e9;
  int near_cycle = -1;
  SupervisorState final_state = SupervisorState::kBoot;
};
ElbowRun runElbowAtATightenedLimit(const test::FirmwareRig& probe, double upper, double lag, int fault_cycle) {
  auto task = config::loadTask<SuctionDims>(test::firmwareSource("config/tasks/suction_sphere.yaml"));
  task->chain.upper[2] = upper;
  task->config.gains.limit_zone = 0.0;  // the damper would keep the elbow off this limit: the test is about the bounds beneath it
  const config::BusConfig bus = config::loadAndCheckBusConfig(test::firmwareSource("config/buses/ur10e_3bus.yaml"));
  std::map<std::string, double> initial;
  for (std::size_t j = 0; j < probe.names.size(); ++j) initial[probe.names[j]] = probe.q0[static_cast<Eigen::Index>(j)];
  firmware::SimPlantOptions po;
  po.drive_lag_s = lag;
  firmware::SimPlant plant(bus, initial, {}, po);
  firmware::Application<SuctionDims> app(std::move(task), bus, plant.firmwareBuses());
  app.perception().publishObject(probe.object, 0);
  firmware::SimulatedClock clock;
  ElbowRun r;
  for (int k = 0; k < 9000 && app.state() != SupervisorState::kStopped && app.state() != SupervisorState::kDone; ++k) {
    if (k == fault_cycle) plant.drive("wrist_2_joint").setFollowingError(true);
    app.runCycle(clock, &plant);
    if (!app.commanding()) continue;
    r.highest = std::max(r.highest, app.targets()[2]);
    if (r.near_cycle < 0 && app.targets()[2] > upper - 0.005) r.near_cycle = k;
  }
  r.final_state = app.state();
  return r;
}

// Issue 19: with the elbow's upper limit tightened to 2.06 rad (the rig starts it at
// 2.0265) a plain approach commanded a target past it (2.060394 rad, 66 counts, in ramo
// sim), and so did a fault arriving while braking. The controller's row 8 keeps the
// *measured* position stoppable; with drives that lag their targets (plant drive_lag) the
// target ran ahead of it by v * lag (0.195 mrad at 2 ms, 0.781 mrad at 5 ms before the
// fix). The firmware's rate limiter now also bounds each target by its own stoppable
// speed (stoppableVelocityBounds on target_), so the safe stop starts stoppable too.
// Property: over limits, lags and fault times around the approach to the limit.
TEST(FirmwareLimits, ATargetNeverPassesATightenedLimitWithLaggingDrivesOrAFaultWhileBraking) {
  test::FirmwareRig probe;  // q0 and the joint names
  // Fault cycles relative to the first cycle the elbow target is within 5 mrad of the limit.
  // Under asan / qemu (test::kReducedWork) two of the six: one before the elbow nears its
  // limit (-10) and one while it brakes onto it (+30), for every limit and lag, with the same
  // checks; each run is ~4 800 cycles of the whole firmware, and the 42 runs took 139 s under
  // ASan and 192 s under qemu. The release build still runs all six offsets (42 runs).
  const std::vector<int> fault_offsets =
      test::kReducedWork ? std::vector<int>{-10, 30} : std::vector<int>{-40, -10, 0, 10, 30, 80};
  int runs = 0;
  for (const double upper : {2.05, 2.06}) {
    for (const double lag : {0.0, 0.002, 0.005}) {
      const ElbowRun plain = runElbowAtATightenedLimit(probe, upper, lag, -1);
      std::printf("limit %.2f, drive lag %.3f s: highest elbow target %.6f rad, near the limit at cycle %d\n", upper, lag,
                  plain.highest, plain.near_cycle);
      ASSERT_GE(plain.near_cycle, 0) << "the approach no longer comes near the limit: no test";
      EXPECT_LE(plain.highest, upper + kLimitTol) << "lag " << lag;
      ++runs;
      for (const int dk : fault_offsets) {
        const ElbowRun f = runElbowAtATightenedLimit(probe, upper, lag, plain.near_cycle + dk);
        EXPECT_EQ(f.final_state, SupervisorState::kStopped) << "fault at near + " << dk;
        EXPECT_LE(f.highest, upper + kLimitTol) << "limit " << upper << ", lag " << lag << ", fault at near + " << dk;
        ++runs;
      }
    }
  }
  EXPECT_EQ(runs, 6 * (1 + static_cast<int>(fault_offsets.size())));  // 42 in the release build
}

// A really infeasible QP while the arm moves (the kQpFallback case above only feeds a NaN
// pose, which the controller rejects before its QP). The task's manifold is a disk of
// R = 5 cm whose (u, v) box [0.04, 0.05]^2 lies outside the circle (|(u, v)| >= 5.7 cm):
// the loader refuses such a task, so it is built here. chi_am starts at the preferred
// value, the centre, where the linearised circle row (eq. 14) and the box rows still
// intersect; the hard box rows pull chi_am towards the box, and from |u| = |v| ~ 2.1 cm on
// the two hard families of constraint 1 contradict each other: the solver reports
// infeasible in the middle of the approach.
TEST(Firmware, InfeasibleQpDuringMotionEndsInSafeStopWithinTheLimits) {
  auto contradictoryManifold = [](config::Task<SuctionDims>& t) {
    manifold::Disk disk;
    disk.radius = 0.05;
    disk.height = 0.04;  // the top of the sphere
    t.manifold.surface = disk;
    for (int i = 0; i < 2; ++i) {
      t.manifold.bounds.lower[i] = 0.04;
      t.manifold.bounds.upper[i] = 0.05;
      t.manifold.bounds.preferred[i] = 0.0;
      t.manifold.bounds.has_preferred[static_cast<std::size_t>(i)] = true;
    }
  };
  test::FirmwareRig rig({}, nullptr, contradictoryManifold);
  ASSERT_LT(rig.stepUntilState(SupervisorState::kApproach, 3000), 3000);
  double v_before = 0.0;
  const int n = rig.stepUntil(
      [&] {
        if (rig.app->state() != SupervisorState::kApproach) return true;
        v_before = rig.app->targetVelocity().norm();
        return false;
      },
      5000);
  ASSERT_LT(n, 5000) << "the QP never became infeasible";
  std::printf("infeasible QP after %d approach cycles, target speed %.4f rad/s, chi_am (%.4f, %.4f)\n", n, v_before,
              rig.app->controllerOutputs().chi[SuctionDims::kFeatures - 3],
              rig.app->controllerOutputs().chi[SuctionDims::kFeatures - 2]);
  EXPECT_GT(n, 50) << "infeasible from the start: not during motion";
  EXPECT_GT(v_before, 1e-3) << "must be moving when the QP becomes infeasible";
  EXPECT_EQ(rig.app->state(), SupervisorState::kSafeStop);
  const auto& out = rig.app->controllerOutputs();
  EXPECT_EQ(out.qp_status, qp::QpStatus::kInfeasible);
  EXPECT_TRUE(out.faults.has(Fault::kQpInfeasible));
  EXPECT_TRUE(out.fallback);
  EXPECT_EQ(rig.app->faults(), fw_fault::kQpFallback);
  EXPECT_GT(rig.app->targetVelocity().norm(), 0.0);  // still decelerating, not a jump to zero

  ASSERT_LT(rig.stepUntilState(SupervisorState::kStopped, 5000), 5000);
  EXPECT_GT(rig.app->cyclesIn(SupervisorState::kSafeStop), 1u);
  EXPECT_GT(rig.app->cyclesIn(SupervisorState::kQuickStop), 0u);
  EXPECT_LE(rig.worst_v_ratio, 1.0 + kTol);
  EXPECT_LE(rig.worst_a_ratio, 1.0 + kTol);
  EXPECT_EQ(rig.app->targetVelocity().norm(), 0.0);
  for (int j = 0; j < 6; ++j) EXPECT_FALSE(rig.app->drive(j).status().operational()) << j;
}

// A simulated clock on which one cycle "takes" slow_ns: the clock reads after the cycle
// (the executor's second read after a wake-up) are that much later.
class SlowCycleClock final : public firmware::Clock {
 public:
  [[nodiscard]] std::int64_t nowNs() override {
    if (reads_++ == 1 && slow_ns_ > 0) {
      now_ns_ += slow_ns_;
      slow_ns_ = 0;
    }
    return now_ns_;
  }
  void sleepUntil(std::int64_t deadline_ns) override {
    if (deadline_ns > now_ns_) now_ns_ = deadline_ns;
    reads_ = 0;
  }
  void slowNextCycle(std::int64_t ns) { slow_ns_ = ns; }

 private:
  std::int64_t now_ns_ = 0, slow_ns_ = 0;
  int reads_ = 0;
};

// A cycle whose computation overruns (10 ms): the executor drops the deadlines it covered,
// so the next wake-up is on time; the watchdog must still see the missed deadline.
TEST(Firmware, ComputeOverrunPastTheWatchdogEndsInSafeStop) {
  test::FirmwareRig rig;
  SlowCycleClock slow;
  rig.run_clock = &slow;
  ASSERT_LT(rig.stepUntilState(SupervisorState::kApproach, 3000), 3000);
  for (int k = 0; k < 800; ++k) rig.step();
  ASSERT_EQ(rig.app->state(), SupervisorState::kApproach);
  ASSERT_GT(rig.app->targetVelocity().norm(), 1e-3);
  slow.slowNextCycle(3000000);  // 3 ms: 2 ms past the next deadline, under the 5 ms watchdog
  for (int k = 0; k < 5; ++k) rig.step();
  EXPECT_EQ(rig.app->state(), SupervisorState::kApproach);
  EXPECT_EQ(rig.app->stats().worst_miss_ns, 2000000);
  EXPECT_EQ(rig.app->stats().worst_lateness_ns, 0);  // every wake-up was on time
  slow.slowNextCycle(10000000);  // 10 ms
  rig.step();
  EXPECT_EQ(rig.app->state(), SupervisorState::kApproach);  // the overrun shows after the cycle
  rig.step();
  EXPECT_EQ(rig.app->state(), SupervisorState::kSafeStop);
  EXPECT_EQ(rig.app->faults(), fw_fault::kWatchdog);
  EXPECT_EQ(rig.app->stats().worst_lateness_ns, 0);
  EXPECT_EQ(rig.app->stats().worst_miss_ns, 9000000);
  EXPECT_GE(rig.app->stats().overruns, 2u);  // (+ any real compute > 1 ms on a loaded machine)
  EXPECT_EQ(rig.app->stats().skipped_deadlines, 2u + 9u);
  ASSERT_LT(rig.stepUntilState(SupervisorState::kStopped, 5000), 5000);
  EXPECT_LE(rig.worst_v_ratio, 1.0 + kTol);
  EXPECT_LE(rig.worst_a_ratio, 1.0 + kTol);
}

// The process signals themselves (the FirmwareFault sigterm case sets the flag directly):
// ramo-firmware's handlers, SIGUSR1 prints the statistics between two cycles, SIGTERM during
// motion safe-stops.
TEST(Firmware, RealSigtermDuringMotionSafeStopsAndSigusr1PrintsTheStatistics) {
  firmware::installSignalHandlers();
  firmware::stopFlag().store(false);
  firmware::reportFlag().store(false);
  firmware::FirmwareOptions o;
  o.stop_flag = &firmware::stopFlag();
  o.report_flag = &firmware::reportFlag();
  test::FirmwareRig rig(o);
  ASSERT_LT(rig.stepUntilState(SupervisorState::kApproach, 3000), 3000);
  for (int k = 0; k < 800; ++k) rig.step();
  ASSERT_GT(rig.app->targetVelocity().norm(), 1e-3);

  ASSERT_EQ(std::raise(SIGUSR1), 0);
  ::testing::internal::CaptureStderr();
  rig.step();
  const std::string report = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(report.find("cycles " + std::to_string(rig.app->cycles()) + ", overruns"), std::string::npos) << report;
  EXPECT_NE(report.find("compute: n="), std::string::npos) << report;
  EXPECT_FALSE(firmware::reportFlag().load());
  EXPECT_EQ(rig.app->state(), SupervisorState::kApproach);

  ASSERT_EQ(std::raise(SIGTERM), 0);  // the process survives: the handler only sets the flag
  rig.step();
  EXPECT_EQ(rig.app->state(), SupervisorState::kSafeStop);
  ASSERT_LT(rig.stepUntilState(SupervisorState::kStopped, 5000), 5000);
  EXPECT_EQ(rig.app->faults(), fw_fault::kSignal);
  EXPECT_GT(rig.app->cyclesIn(SupervisorState::kSafeStop), 1u);
  EXPECT_LE(rig.worst_v_ratio, 1.0 + kTol);
  EXPECT_LE(rig.worst_a_ratio, 1.0 + kTol);
  firmware::stopFlag().store(false);
}

TEST(Firmware, StalePerceptionHoldsAndResumesWhenItComesBack) {
  firmware::FirmwareOptions o;
  o.perception_max_age_s = 0.05;
  o.hold_timeout_s = 5.0;
  test::FirmwareRig rig(o);
  rig.stepLiveIntoApproach(500);
  ASSERT_EQ(rig.app->state(), SupervisorState::kApproach);
  for (int k = 0; k < 1000; ++k) rig.step();  // no perception for 1 s
  EXPECT_EQ(rig.app->state(), SupervisorState::kHold);
  EXPECT_EQ(rig.app->targetVelocity().norm(), 0.0);  // standing still
  for (int k = 0; k < 10; ++k) {
    rig.publishPerception();
    rig.step();
  }
  EXPECT_EQ(rig.app->state(), SupervisorState::kApproach);
  EXPECT_EQ(rig.app->faults(), 0u);
  EXPECT_LE(rig.worst_v_ratio, 1.0 + kTol);
  EXPECT_LE(rig.worst_a_ratio, 1.0 + kTol);
}

// The point cloud has its own age (issue 18's gap, found in session 8): with the object pose
// still fresh, a cloud that stops coming holds the approach standing still with its own
// reason, resumes when frames come back, and stops safely after hold_timeout_s; with no
// cloud ever the task does not start.
TEST(Firmware, StaleCloudHoldsResumesAndTimesOut) {
  firmware::FirmwareOptions o;
  o.perception_max_age_s = 0.05;
  o.hold_timeout_s = 1.5;
  test::FirmwareRig rig(o);
  rig.stepLiveIntoApproach(500);
  ASSERT_EQ(rig.app->state(), SupervisorState::kApproach);
  ASSERT_GT(rig.app->targetVelocity().norm(), 1e-3) << "must be moving when the camera stalls";
  for (int k = 0; k < 1000; ++k) {  // object poses only, for 1 s
    rig.publishObject();
    rig.step();
  }
  EXPECT_EQ(rig.app->state(), SupervisorState::kHold);
  EXPECT_EQ(rig.app->holdReason(), firmware::HoldReason::kCloudStale);
  EXPECT_STREQ(firmware::toString(rig.app->holdReason()), "point cloud stale");
  EXPECT_EQ(rig.app->targetVelocity().norm(), 0.0);
  for (int k = 0; k < 10; ++k) {
    rig.publishPerception();
    rig.step();
  }
  EXPECT_EQ(rig.app->state(), SupervisorState::kApproach);
  EXPECT_EQ(rig.app->faults(), 0u);
  for (int k = 0; k < 3000 && rig.app->state() != SupervisorState::kStopped; ++k) {
    rig.publishObject();
    rig.step();
  }
  EXPECT_EQ(rig.app->state(), SupervisorState::kStopped);
  EXPECT_EQ(rig.app->faults(), fw_fault::kPerceptionStale);
  EXPECT_LE(rig.worst_v_ratio, 1.0 + kTol);
  EXPECT_LE(rig.worst_a_ratio, 1.0 + kTol);
}

TEST(Firmware, NoCloudYetDoesNotStartTheTask) {
  firmware::FirmwareOptions o;
  o.perception_max_age_s = 0.05;
  test::FirmwareRig rig(o);
  for (int k = 0; k < 3000; ++k) {
    rig.publishObject();
    rig.step();
  }
  EXPECT_EQ(rig.app->state(), SupervisorState::kReady);
  EXPECT_EQ(rig.app->cyclesIn(SupervisorState::kApproach), 0u);
  rig.publishPerception();
  rig.step();
  EXPECT_EQ(rig.app->state(), SupervisorState::kApproach);
}

TEST(Firmware, DriveStartUpFailureStopsWithoutCommanding) {
  test::FirmwareRig rig;
  rig.plant->drive("wrist_2_joint").abortSdoOn(0x6060, 0x06090030);
  const int n = rig.stepUntilState(SupervisorState::kStopped, 3000);
  EXPECT_LT(n, 3000);
  EXPECT_NE(rig.app->faults() & fw_fault::kStartUp, 0u);
  EXPECT_EQ(rig.app->cyclesIn(SupervisorState::kApproach), 0u);
  EXPECT_FALSE(rig.app->commanding());
}

// Start-up state check (issue 19): a joint measured outside its URDF limits (plus the stated
// margin, FirmwareOptions::start_limit_margin) before Ready is refused: the drives are
// disabled, nothing is commanded, and the refusal names the joint, its value and its limits.
TEST(FirmwareStartUp, AJointOutsideItsLimitsIsRefusedBeforeReady) {
  // The elbow's limits tightened to [-0.5, 0.5] rad; the rig powers it on at ~1.9 rad.
  test::FirmwareRig rig({}, nullptr, [](config::Task<SuctionDims>& t) {
    t.chain.lower[2] = -0.5;
    t.chain.upper[2] = 0.5;
  });
  const int n = rig.stepUntilState(SupervisorState::kStopped, 3000);
  ASSERT_LT(n, 3000) << firmware::toString(rig.app->state());
  EXPECT_EQ(rig.app->cyclesIn(SupervisorState::kReady), 0u);
  EXPECT_EQ(rig.app->cyclesIn(SupervisorState::kApproach), 0u);
  EXPECT_NE(rig.app->faults() & fw_fault::kJointLimits, 0u);
  EXPECT_FALSE(rig.app->commanding());
  const firmware::StartUpRefusal& r = rig.app->startUpRefusal();
  EXPECT_EQ(r.joint, 2);
  EXPECT_NEAR(r.value, rig.q0[2], 1e-4);
  EXPECT_DOUBLE_EQ(r.upper, 0.5);
  EXPECT_DOUBLE_EQ(r.lower, -0.5);
  EXPECT_STREQ(firmware::fwFaultText(fw_fault::kJointLimits), "joint outside its limits at start-up");
}

TEST(FirmwareStartUp, AJointJustInsideTheMarginStartsAndAWrongOffsetIsRefused) {
  test::FirmwareRig probe;  // for q0 and the joint names
  // Within the margin: a limit 5 mrad below the measured elbow (margin 10 mrad) still starts.
  {
    const double q2 = probe.q0[2];
    test::FirmwareRig rig({}, nullptr, [q2](config::Task<SuctionDims>& t) { t.chain.upper[2] = q2 - 0.005; });
    EXPECT_LT(rig.stepUntilState(SupervisorState::kReady, 3000), 3000) << firmware::toString(rig.app->state());
    EXPECT_EQ(rig.app->startUpRefusal().joint, -1);
  }
  // The case: wrist_3 given offset_rad 10 in the firmware's bus file (the plant's
  // encoder has the true one), so the joint measures ~10 rad beyond the truth, past +-2 pi.
  auto task = config::loadTask<SuctionDims>(test::firmwareSource("config/tasks/suction_sphere.yaml"));
  const config::BusConfig plant_bus = config::loadAndCheckBusConfig(test::firmwareSource("config/buses/ur10e_3bus.yaml"));
  config::BusConfig fw_bus = plant_bus;
  fw_bus.buses[2].drives[1].drive.scale.offset_rad += 10.0;
  std::map<std::string, double> initial;
  for (std::size_t j = 0; j < probe.names.size(); ++j) initial[probe.names[j]] = probe.q0[static_cast<Eigen::Index>(j)];
  firmware::SimPlant plant(plant_bus, initial);
  firmware::Application<SuctionDims> app(std::move(task), fw_bus, plant.firmwareBuses());
  app.perception().publishObject(probe.object, 0);
  firmware::SimulatedClock clock;
  for (int k = 0; k < 3000 && app.state() != SupervisorState::kStopped; ++k) app.runCycle(clock, &plant);
  EXPECT_EQ(app.state(), SupervisorState::kStopped);
  EXPECT_EQ(app.cyclesIn(SupervisorState::kApproach), 0u);
  EXPECT_NE(app.faults() & fw_fault::kJointLimits, 0u);
  EXPECT_EQ(app.startUpRefusal().joint, 5);
  EXPECT_GT(std::abs(app.startUpRefusal().value), 6.3);
}

TEST(Firmware, RefusesABusFileWhoseJointsDoNotMatchTheUrdf) {
  auto task = config::loadTask<SuctionDims>(test::firmwareSource("config/tasks/suction_sphere.yaml"));
  config::BusConfig bus = config::loadAndCheckBusConfig(test::firmwareSource("config/buses/ur10e_3bus.yaml"));
  bus.buses[0].drives[0].joint = "no_such_joint";
  firmware::SimPlant plant(bus, {});
  EXPECT_THROW(firmware::Application<SuctionDims>(std::move(task), bus, plant.firmwareBuses()), config::ConfigError);
}

TEST(Firmware, ReplayedEnableAndRunSessionReachesApproachAndCommandsTheSameMotion) {
  hal::CandumpWriter writer(static_cast<std::FILE*>(nullptr), std::size_t{32} << 20, false);
  test::FirmwareRig rig({}, &writer);
  ASSERT_LT(rig.stepUntilState(SupervisorState::kApproach, 3000), 3000);
  for (int k = 0; k < 500; ++k) rig.step();
  ASSERT_EQ(writer.linesDropped(), 0u);
  const std::string log(writer.text());

  // The same application code against the log, on a simulated clock (no plant).
  auto task = config::loadTask<SuctionDims>(test::firmwareSource("config/tasks/suction_sphere.yaml"));
  std::vector<std::unique_ptr<hal::CandumpReplayBus>> replay;
  std::vector<hal::CanBus*> buses;
  for (const config::BusEntry& e : rig.bus.buses) {
    replay.push_back(std::make_unique<hal::CandumpReplayBus>(log, firmware::replayOptions(e.interface)));
    if (!e.drives.empty()) {
      EXPECT_GT(replay.back()->size(), 0u) << e.interface;
    }
    buses.push_back(replay.back().get());
  }
  firmware::Application<SuctionDims> app(std::move(task), rig.bus, buses);
  app.perception().publishObject(rig.object, 0);
  firmware::SimulatedClock clock;
  for (std::uint64_t k = 0; k < rig.app->cycles(); ++k) app.runCycle(clock);
  EXPECT_EQ(app.state(), SupervisorState::kApproach);
  EXPECT_EQ(app.cyclesIn(SupervisorState::kApproach), rig.app->cyclesIn(SupervisorState::kApproach));
  EXPECT_EQ(app.faults(), 0u);
  for (int j = 0; j < 6; ++j) EXPECT_EQ(app.targets()[j], rig.app->targets()[j]) << j;  // bit for bit
  EXPECT_GT((app.targets() - rig.q0).norm(), 1e-3);
}

TEST(Firmware, HistogramBinsAndQuantiles) {
  firmware::CycleHistogram h(10000);
  for (int i = 0; i < 99; ++i) h.add(25000);
  h.add(5000000);  // overflow
  EXPECT_EQ(h.count(), 100u);
  EXPECT_EQ(h.bin(2), 99u);
  EXPECT_EQ(h.overflow(), 1u);
  EXPECT_EQ(h.quantileNs(0.5), 30000);
  EXPECT_EQ(h.maxNs(), 5000000);
  EXPECT_EQ(h.minNs(), 25000);
}

TEST(Firmware, LatestValueGivesTheNewest) {
  firmware::LatestValue<int> v;
  int out = -1;
  EXPECT_FALSE(v.read(out));
  v.publish(1);
  v.publish(2);
  ASSERT_TRUE(v.read(out));
  EXPECT_EQ(out, 2);
  ASSERT_TRUE(v.read(out));
  EXPECT_EQ(out, 2);
  v.publish(3);
  ASSERT_TRUE(v.read(out));
  EXPECT_EQ(out, 3);
}

}  // namespace
}  // namespace ramo
